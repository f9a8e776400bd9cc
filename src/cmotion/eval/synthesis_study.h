// The shape-synthesis measurement on the figure generator's truth: where
// animate's mask IoU is lost. For every motion (reference: the adult) and
// object body, the photo's contour S_1 is moved through the reference
// motion (synth/shape_synthesis) and S_t, filled, is scored against the
// object body's true mask at t — no mesh, texture or carving. The same with
// the true partners (S_1's material on the reference), with the reference's
// true trajectories (frame 0's material followed through the motion, hidden
// or not), and with the adult itself as the photo (same body: the ceiling
// of the reference trajectories), and the reference's points at t carried
// onto the object body by their material (the ceiling of any transfer of
// those points). Per part of the truth (eval/part_scores.h): the whole of
// animate (mesh, texture, carving) and the photo held still, and the shapes'
// cover.
#pragma once

#include <string>
#include <vector>

#include "cmotion/eval/part_scores.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/synth/shape_synthesis.h"

namespace cmotion {

struct SynthesisStudyOptions {
  int points = 200;
  int frames = 24;
  ShapeSynthesisOptions synthesis;
  /// The trajectories denoised on the contour manifold (animate's
  /// --manifold; off by default there too, see docs/paper-map.md).
  bool use_manifold = false;
  /// Boundary jitter of the reference masks (±pixels; the truth stays clean).
  double jitter = 0;
  /// As animate: the reference frames' colours in the chaining of its
  /// trajectories (AnimateOptions::reference_colour_weight; 0: masks alone)
  /// and their sliding smoothed over this many frames (SmoothAlongContours).
  double reference_colour_weight = CorrespondenceOptions{}.appearance_weight;
  double trajectory_smoothing = 1.0;
  /// Also animate each case whole (Animate from reference frame 0, the
  /// settings above, the rest as AnimateOptions' defaults) and score it and
  /// the photo held still per part (SynthesisStudyRow::parts).
  bool score_parts = true;
  PartScoreOptions part_scores;
};

/// Per part group of the truth (puppet::PartGroup order), summed over
/// frames 1…frames−1 (eval/part_scores.h). The shapes (the filled S_t, no
/// texture) are scored for their cover alone: `miscoloured` stays 0.
struct SynthesisPartCounts {
  std::vector<PartCounts> animate;  // Animate's frames and masks
  std::vector<PartCounts> held;     // the photo (frame 0) held still
  std::vector<PartCounts> estimated, true_partners, true_paths, true_map;
};

struct SynthesisStudyRow {
  std::string motion;
  std::string body;  // "adult": the reference's own body as the photo
  /// Mean IoU over frames 1…frames−1 of the filled S_t against the truth.
  double estimated = 0;      // animate's trajectories and partners
  double true_partners = 0;  // estimated trajectories, true partners
  double true_paths = 0;     // true material trajectories, estimated partners
  /// Each estimated partner's position at t carried onto the object body by
  /// its material (the figure generator's part-wise map): the outline a
  /// perfect transfer of the reference's points would give.
  double true_map = 0;
  double worst = 1;  // worst frame of `estimated`
  /// `estimated` against the other reading of the truth: the object body
  /// performing the motion with its own grounded root motion (the rest
  /// against the adult's root motion scaled by the height ratio).
  double own_motion = 0;
  /// With SynthesisStudyOptions::score_parts (else empty).
  SynthesisPartCounts parts;
};

/// The table's rows: every motion (the adult performing it as the
/// reference) with every body preset as the photo.
std::vector<SynthesisStudyRow> RunSynthesisStudy(const SynthesisStudyOptions& options);

}  // namespace cmotion
