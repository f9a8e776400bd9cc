// The repair measurement on the figure generator's truth: for every motion
// and object body, a clip of that body with a gap of each length taken out
// of its middle, repaired by each method with the adult performing the
// motion at another speed and phase as the reference, and scored against
// the clip's own frames, also per part of the truth (eval/part_scores.h).
#pragma once

#include <string>
#include <vector>

#include "cmotion/eval/part_scores.h"
#include "cmotion/pipeline/repair.h"

namespace cmotion {

struct RepairStudyOptions {
  std::vector<std::string> methods = {"paper", "linear", "flow", "hold"};
  std::vector<int> gaps = {4, 8, 16};
  /// Object bodies (the reference is the adult).
  std::vector<std::string> bodies = {"tall-slim", "stocky", "child", "long-legged"};
  /// Motions (empty: every motion the generator has).
  std::vector<std::string> motions;
  int clip_frames = 40;
  /// The reference: this many frames, cycles this much faster than the
  /// clip's, starting this far (cycles) into its cycle.
  int reference_frames = 60;
  double reference_speed = 0.8;
  double reference_phase = 0.3;
  RepairOptions repair;
  PartScoreOptions part_scores;
};

struct RepairStudyRow {
  std::string method;  // asked
  std::string used;    // what filled the gap
  std::string motion;
  std::string body;
  int gap = 0;
  double iou = 0;       // mean over the gap's frames
  double worst = 1;     // its worst frame
  double accuracy = 0;  // the paper's
  double texture = 0;   // mean texture error (0–255) where defined
  double cost = 0;      // kPaper: the chosen span's eq. 16 cost
  double seconds = 0;
  /// Per part group of the truth (puppet::PartGroup order), summed over the
  /// gap's frames.
  std::vector<PartCounts> parts;
};

/// One row per motion, body, gap length and method, in that nesting.
std::vector<RepairStudyRow> RunRepairStudy(const RepairStudyOptions& options);

}  // namespace cmotion
