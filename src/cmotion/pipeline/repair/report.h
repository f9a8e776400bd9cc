// What a clip's repair did (RepairClip): the inputs as asked, where the
// person's masks came from, the frames missing and why, and each gap's
// repair; its JSON is the command's run.json.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cmotion/pipeline/repair/clip_options.h"
#include "cmotion/pipeline/repair/gap.h"

namespace cmotion {

/// A frame to repair and why.
struct MissingFrame {
  int index = 0;
  /// "absent", "blank", "no mask", "no person", "area jump", "position
  /// jump", "shape outlier", "given".
  std::string reason;
};

/// A clip's repair, filled by RepairClip (the inputs from its clip and
/// options; `reference`, `reference_source` and `seconds` by its caller).
struct RepairReport {
  /// The clip (ClipSource::path), the masks (ClipRepairOptions::masks), the
  /// reference as named ("self" without one) and the frames asked
  /// (ClipRepairOptions::missing).
  std::string video, masks, reference = "self", missing_asked;
  /// How the reference was read, as JSON text (an object; default: self).
  std::string reference_source = R"({"from":"self"})";
  /// The repair's options (RepairOptions: the method and the parameters
  /// run.json lists).
  RepairOptions repair;
  int frames = 0;
  std::string masks_from;  // "folder", "clip", "extracted", "tracked"
  /// "tracked": the person's track, how it was chosen, its frames and the
  /// people tracked in the clip.
  int person_track = -1;
  std::string person_why;
  int person_first = 0, person_last = -1, people = 0;
  /// "extracted": frames beside the gaps whose foreground holds another
  /// region at least a third of the largest's size (several people: the
  /// largest, taken as the person, may not be the same one either side).
  std::vector<int> several_people_at;
  std::vector<MissingFrame> missing;
  /// Per gap, with its frames and masks released once written.
  std::vector<GapResult> gaps;
  /// The whole run, seconds (set by the caller that timed it).
  double seconds = 0;

  /// The report as `cmotion repair` writes it to run.json.
  nlohmann::json ToJson() const;
};

/// The former name of RepairReport.
using ClipRepairReport = RepairReport;

}  // namespace cmotion
