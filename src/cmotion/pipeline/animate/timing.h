// animate's timing stage: the reference times the output frames play (the
// speed, the frame count), a cyclic reference played round again past its
// end and any other held, the trajectories resampled at those times, and
// the share of the reference's travel the person follows.
#pragma once

#include <vector>

#include "cmotion/core/types.h"
#include "cmotion/pipeline/animate/options.h"

namespace cmotion {

/// A motion's cycle: the shift `period` (frames) at which its postures,
/// each centred on its points' mean, come back nearest (`mismatch`: the RMS
/// point distance between frames a period apart, over the RMS distance of
/// the postures from their mean; 0 a perfect repeat), and the points' mean
/// moved per period (`drift`). period 0: none found.
struct MotionCycle {
  int period = 0;
  double mismatch = 1;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
};

/// The cycle of `trajectories` (one 2 by n block per frame): the first
/// local minimum of the mean distance between frames P apart, after that
/// distance has risen to half its largest, for 2 <= P <= m - 1 (m frames).
MotionCycle FindCycle(const std::vector<Points2>& trajectories);

/// Trajectories (one 2 by n block per frame, m >= 2) at fractional `times`:
/// on the contour manifold (ContourManifold::PostureAt: linear between its
/// back-projected postures, extended past the ends), or, without
/// `on_manifold`, linear between the frames themselves (extended past the
/// ends along the first and last steps).
std::vector<Points2> ResampleTrajectories(const std::vector<Points2>& trajectories,
                                          const std::vector<double>& times, bool on_manifold);

/// The output frames' motion: one entry per output frame in each vector.
struct Timeline {
  /// The reference points the frame follows (2 by n_ref), less the travel
  /// the person does not follow.
  std::vector<Points2> trajectories;
  /// Their root (TrackRoot), less the same travel.
  std::vector<Eigen::Vector2d> root;
  /// The reference frame (counted from the start) nearest the frame's time:
  /// the one the carving and the self-check follow.
  std::vector<int> nearest;
  /// What was added to the frame's points by looping (whole periods'
  /// drift) and taken off them for the travel: both put back for the
  /// carving, whose reference mask stays where the reference is.
  std::vector<Eigen::Vector2d> looped_shift, untravelled;
  /// The reference's cycle (looked for when the output plays past its end),
  /// whether it was played round again, and the first output frame holding
  /// the last posture of a reference that is not cyclic (-1: none).
  MotionCycle cycle;
  bool looped = false;
  int held_from = -1;
  int size() const { return static_cast<int>(trajectories.size()); }
};

/// The timing of `trajectories` (one 2 by n block per reference frame from
/// the start on, m >= 2) by AnimateOptions::times, speed, frames, loop,
/// cycle_tolerance, resample_on_manifold and travel.
Timeline TimeMotion(std::vector<Points2> trajectories, const AnimateOptions& options);

}  // namespace cmotion
