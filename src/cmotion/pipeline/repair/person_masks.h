// The person chosen and their masks: from a folder, from the clip's own
// mask_NNNN.png, one track of everyone tracked against the clip's median
// (--person, --person-id), or each frame's largest foreground region.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/clip_options.h"
#include "cmotion/pipeline/repair/clip_source.h"
#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/report.h"
#include "cmotion/segment/tracks.h"

namespace cmotion::repair {

/// Whether `o` names the person (ClipRepairOptions::person_id or
/// person_seed).
bool PersonNamed(const ClipRepairOptions& o);

/// Where the person's masks come from, and each frame's.
class PersonMasks {
 public:
  /// `folder`: ClipRepairOptions::masks; `background`: the clip's median.
  /// `person_frame`, `longest_gap`: for a person named in `o`
  /// (PersonNamed), the frame the seed is in and the longest gap named (the
  /// tracker bridges it); `report` gets the track chosen. Throws InputError
  /// for a person named with masks given, or a seed's frame not in the clip.
  PersonMasks(const ClipSource& clip, const std::filesystem::path& folder,
              const cv::Mat& background, const ClipRepairOptions& o, int person_frame,
              int longest_gap, RepairReport* report);
  /// "folder", "clip", "tracked" or "extracted".
  const std::string& from() const { return from_; }
  /// Whether the masks are made from the frames (tracked or extracted).
  bool extracted() const { return from_ == "extracted" || from_ == "tracked"; }
  /// Whether frame `index` has a mask.
  bool has(int index) const { return extracted() || paths_.count(index) > 0; }
  /// Whether frame `index` may hold the person: a tracked one only within
  /// the track's span.
  bool covers(int index) const {
    return from_ != "tracked" || (index >= track_.first && index <= track_.last());
  }
  /// The mask of frame `index` (its colours `image`); throws InputError when
  /// a mask file is absent or of another size.
  cv::Mat Of(int index, const cv::Mat& image) const;

 private:
  // Everyone tracked against the clip's median, the person named kept.
  void Track(const ClipRepairOptions& o, int frame, int longest_gap, RepairReport* report);

  const ClipSource& clip_;
  cv::Mat background_;
  std::string from_;
  std::map<int, std::filesystem::path> paths_;
  PersonTrack track_;
};

/// With extracted masks (each frame's largest region taken for the person):
/// the frames nearest the gaps (`contexts`, nearest first) whose
/// foreground against `background` holds another region at least a third
/// of the largest's size (and 150 pixels), in order.
std::vector<int> SeveralPeopleAt(const std::vector<GapContext>& contexts,
                                 const cv::Mat& background);

}  // namespace cmotion::repair
