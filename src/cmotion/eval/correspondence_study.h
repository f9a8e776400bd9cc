// The correspondence measurement on the figure generator's truth: every
// motion and body, consecutive frames, frames 5 apart, and the same pose on
// two bodies, scored at each stage (assignment, corrected, final).
#pragma once

#include <string>
#include <vector>

#include "cmotion/contour/contour.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"

namespace cmotion {

enum class PairKind { kConsecutive, kFiveApart, kCrossBody };
const char* PairKindName(PairKind kind);

struct StageAccuracy {
  double assignment = 0;  // (a) eq. 1 alone
  double corrected = 0;   // (b) with eq. 3–4
  double final = 0;       // (c) the full method
  double swapped = 0;     // (c)'s matches on the other side's limb (SwapFraction)
  int pairs = 0;
  int points = 0;     // scored points
  int junctions = 0;  // left out: ambiguous material
  int hidden = 0;     // left out: material not on the other contour
};

struct CorrespondenceStudyRow {
  std::string motion;
  std::string body;  // the body of the pair's first frame (cross-body: the object)
  PairKind kind;
  StageAccuracy accuracy;
};

struct CorrespondenceStudyOptions {
  ContourOptions contour;
  CorrespondenceOptions correspondence;
  /// Frames sampled per motion and body (start frames of the pairs).
  std::vector<int> start_frames = {1, 5, 9, 13, 17};
  /// Body of the reference for the cross-body pairs; every other preset is
  /// an object body.
  std::string reference_body = "adult";
  /// Per-point jitter of the mask boundary (±pixels, 0: clean), for the
  /// noise-robustness measurement; applied to both masks.
  double boundary_jitter = 0;
  /// Samples over which the contour is smoothed where its colours are read
  /// (ContourAppearance's `smoothing`).
  double appearance_smoothing = kAppearanceSmoothing;
  unsigned seed = 1;
  // With correspondence.appearance_weight > 0 the frames' colours just
  // inside the outline join the matching of two frames of one sequence
  // (consecutive, 5 apart, trajectories; not the cross-body pairs: two
  // people do not share their clothes).
};

/// Runs the study; rows per motion, body and pair kind (the reference body
/// has no cross-body row), accuracy averaged over pairs (each pair weighted
/// by its scored points).
std::vector<CorrespondenceStudyRow> RunCorrespondenceStudy(
    const CorrespondenceStudyOptions& options);

/// Accuracy of chained trajectories (match/trajectories.h) against the
/// material of frame 0's points, per motion, for one chaining mode.
struct TrajectoryStudyRow {
  std::string motion;
  std::vector<double> accuracy_at;  // accuracy at each frame t (t = 0 .. m-1)
  double mean = 0;                  // over frames 1 .. m-1
};
std::vector<TrajectoryStudyRow> RunTrajectoryStudy(const CorrespondenceStudyOptions& options,
                                                   int frames, ChainMode mode);

/// Totals of one pair kind over the rows of `motion` and `body` (empty:
/// every motion, every body), each pair weighted by its scored points.
StageAccuracy TotalForKind(const std::vector<CorrespondenceStudyRow>& rows, PairKind kind,
                           const std::string& motion = "", const std::string& body = "");

}  // namespace cmotion
