// animate's start and pose check (paper eq. 16): the reference frame the
// photo's pose matches, given or the nearest, and how near the photo's
// pose comes to any reference frame.
#pragma once

#include <vector>

#include "cmotion/match/correspondence.h"
#include "cmotion/pipeline/animate/options.h"

namespace cmotion {

/// The start and the photo's shape distances to the reference frames.
struct StartChoice {
  int start = 0;
  /// Eq. 16 distance of the photo to each reference frame but the last
  /// (when the start is chosen, or with AnimateOptions::pose_check; else
  /// empty), and the nearest of them (-1: not measured).
  std::vector<double> distances;
  int nearest = -1;
};

/// AnimateOptions::start, or (-1) the reference frame nearest `photo`
/// among `reference` (all its frames, frame 0 first). Throws InputError
/// when the start leaves fewer than two frames.
StartChoice ChooseStart(const DescribedContour& photo,
                        const std::vector<DescribedContour>& reference,
                        const AnimateOptions& options, int threads);

}  // namespace cmotion
