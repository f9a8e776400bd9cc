// animate's reference stage: the reference motion read (masks held
// cropped, colour frames read as they are needed) and described: every
// frame's contour M_t and its shape contexts (paper §II.A.1's input).
#pragma once

#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/io/cropped_masks.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/pipeline/animate/options.h"

namespace cmotion {

struct AnimateTimings;

/// The reference's colour frames, each read when its colours are sampled
/// (along its contour, for the matching) and let go: `count` frames (0:
/// none, or one per mask), `frame(i)` frame i (CV_8UC3/4, the masks' size;
/// it may be called from several threads at once).
struct ReferenceImages {
  int count = 0;
  std::function<cv::Mat(int)> frame;
};

/// Frames already in memory as ReferenceImages (they must outlive it).
ReferenceImages HeldImages(const std::vector<cv::Mat>& images);

/// The reference frames' contours and their shape contexts (with their
/// colours along the contour when AnimateOptions::reference_colour_weight
/// and the images ask for them), frame `first` first.
struct DescribedReference {
  int first = 0;
  std::vector<Contour> contours;
  std::vector<DescribedContour> described;
  int size() const { return static_cast<int>(contours.size()); }
};

/// Every frame of `reference` described, on `threads` threads (a bad frame
/// is named as a loop in order would); `timings` gets the contours' and the
/// descriptions' seconds.
DescribedReference DescribeReference(const CroppedMasks& reference, const ReferenceImages& images,
                                     const AnimateOptions& options, int threads,
                                     AnimateTimings* timings);

/// The frames of `all` from `start` on: moved out of `all` (left empty),
/// or, with `keep_all`, copied.
DescribedReference FromStart(DescribedReference* all, int start, bool keep_all);

}  // namespace cmotion
