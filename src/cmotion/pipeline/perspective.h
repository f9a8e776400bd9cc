// The reference's drift in depth: a person walking towards or away from
// the camera grows or shrinks in the image and their feet move down or up
// it. Transferred as it is, that drift shrinks the photo's person and lifts
// them off their ground line. Estimated from the person's height and where
// their feet are (a change of height that does not move the feet, as in a
// squat, is not depth) and removed from the reference trajectories before
// the synthesis.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"

namespace cmotion {

struct PerspectiveOptions {
  /// Removed only when the fitted trend changes the person's height by at
  /// least this fraction over the frames (smaller drifts are left in the
  /// motion) …
  double min_change = 0.08;
  /// … and the straight line explains at least this fraction of the
  /// depth's variance (R²), and the ground line moves with the scale (up
  /// the image as it shrinks) by at least `min_ground_drift` of the
  /// figure's height.
  double min_fit = 0.3;
  double min_ground_drift = 0.02;
  void Check() const;
};

/// The fitted drift, as a pinhole camera sees it: frame t is the scene at
/// frame 0's depth scaled by `scale[t]` about `centre` (the principal
/// point's x and the horizon's y).
struct PerspectiveTrend {
  bool applied = false;
  double fit = 0;           // R² of the depth's line
  double ground_drift = 0;  // the feet's move over the frames, in heights (down > 0)
  std::vector<double> scale;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  /// The scale of the last frame relative to frame 0 by the fitted trend
  /// (reported whether or not it was applied; 1 when there is none).
  double TotalChange() const { return scale.empty() ? 1.0 : scale.back(); }
};

/// Fits the person's depth (the inverse of their height in the image) as a
/// straight line in t (a steady pace) over the trajectories (2 by n per
/// frame, frame 0 first, at least 2 frames), and the horizon from how the
/// lowest point moves with the scale; `centre_x` is the principal point's x
/// (the image's middle). `applied` when the height changes by `min_change`
/// or more, the line explains it and the feet move with it.
PerspectiveTrend FitPerspective(const std::vector<Points2>& trajectories, double centre_x,
                                const PerspectiveOptions& options = {});

/// Frame t's points with the drift removed (scaled by 1 / scale[t] about
/// the centre), or as they are when it was not applied.
Points2 RemovePerspective(const PerspectiveTrend& trend, int t, const Points2& points);
/// The inverse: points of the normalized frame t back in the image.
Points2 RestorePerspective(const PerspectiveTrend& trend, int t, const Points2& points);

}  // namespace cmotion
