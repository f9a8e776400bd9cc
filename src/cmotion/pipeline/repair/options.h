// The options of one gap's repair (RepairGap).
#pragma once

#include "cmotion/pipeline/animate.h"
#include "cmotion/pipeline/repair/method.h"

namespace cmotion {

/// How one gap is repaired (RepairGap): the method, the span search's
/// terms and limits, the fallbacks and the synthesis.
struct RepairOptions {
  RepairMethod method = RepairMethod::kPaper;
  int points = 200;
  /// K: good frames on each side of the gap, beyond M_s and M_e, whose
  /// postures join the span search (a bend's way down is then not taken
  /// for its way up).
  int context = 5;
  /// Synthesize forward from M_s and backward from M_e and blend the two
  /// along the gap (shapes by their signed distances, textures cross-faded,
  /// each end's position carried to the other's); off: forward only.
  bool blend = true;
  /// Reference frames per clip frame that a span may play at.
  double min_rate = 0.25, max_rate = 4.0;
  /// Also try the reference mirrored left to right (someone walking the
  /// other way): the orientation whose postures the frames beside the gap
  /// are nearer to (eq. 16) is used.
  bool allow_mirror = true;
  /// The weight of the span search's height term (SpanHeights; 0: eq. 16
  /// alone).
  double height_weight = 1.0;
  /// A cost per octave of a span's rate away from 1 (the reference at the
  /// clip's own pace), beside eq. 16: where the shapes tell spans apart only
  /// weakly (small, noisy silhouettes), a span is not slowed to a standstill.
  double rate_weight = 0.0;
  /// Where the best span's cost lies between these two, the synthesis is
  /// mixed (BlendLayers) with the linear interpolation of the two ends, the
  /// more so the higher the cost, and is linear's alone above the second:
  /// a span that matches poorly (another person's small, noisy silhouettes)
  /// says little about the gap's shapes.
  double linear_mix_from = 0.30, linear_mix_to = 0.40;
  /// A gap whose best span costs more than this (eq. 16, the mean over the
  /// frames matched) is filled by kLinear instead, and the result says so.
  double max_cost = 0.6;
  /// kPaper with a reference whose best span costs more than this: the
  /// person's own motion (the good frames either side of the gap, OwnMotion)
  /// is tried as the reference too, and the cheaper of the two is used
  /// (another person's small, noisy silhouettes seldom follow the gap as
  /// closely as the person's own steps do). Infinity: never.
  double own_motion_from = 0.35;
  /// A run of the person's own good frames needs this many to serve.
  int own_min_frames = 8;
  /// Threads for the span search's shape distances (0: every core); the
  /// result is the same for any count.
  int threads = 0;
  /// The synthesis and rendering (start, times and background are set per
  /// gap).
  AnimateOptions animate;
  /// A CheckError naming the field out of range.
  void Check() const;
};

}  // namespace cmotion
