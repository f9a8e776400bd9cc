// animate's trajectories (paper §II.A.2): the reference frames' points
// chained from the start frame on, optionally denoised on the contour
// manifold, their sliding along the contour smoothed, and the reference's
// drift in depth removed.
#pragma once

#include <vector>

#include "cmotion/core/types.h"
#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/reference.h"
#include "cmotion/pipeline/perspective.h"

namespace cmotion {

/// The reference's motion as trajectories: one 2 by n_ref block per
/// reference frame from the start on.
struct ChainedMotion {
  std::vector<Points2> trajectories;
  /// The drift in depth as fitted (`applied` when removed from them).
  PerspectiveTrend perspective;
};

/// The trajectories through `reference` (its frames from the start on);
/// `frame_width`: the reference frames' width (the perspective's centre
/// line is at its half). `timings` gets the chaining's seconds.
ChainedMotion ChainMotion(const DescribedReference& reference, const AnimateOptions& options,
                          int frame_width, int threads, AnimateTimings* timings);

}  // namespace cmotion
