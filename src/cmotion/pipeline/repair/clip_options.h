// The options of a whole clip's repair (RepairClip).
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/options.h"

namespace cmotion {

/// How a clip is repaired: the missing frames (given or found), the
/// person's masks and who the person is, each gap's repair, the person's
/// own motion, and a damaged frame's composition.
struct ClipRepairOptions {
  /// "A-B[,C-D...]" (ParseMissing) or "auto".
  std::string missing = "auto";
  /// The person's masks (`mask_NNNN.png` by index); empty: the clip's own,
  /// else extracted against the median of the clip's frames.
  std::filesystem::path masks;
  RepairOptions repair;
  /// auto: a frame is blank when the mean of its channels is under this
  /// and their standard deviation under `blank_spread` (black, or one flat
  /// colour at any level when its spread is under 2).
  double blank_level = 12, blank_spread = 6;
  /// auto: a silhouette whose area is under this fraction of the clip's
  /// median, or jumps by this factor against the median of its neighbours
  /// (3 each side), is abnormal; so is one whose eq. 16 distance to both
  /// neighbours exceeds `shape_factor` times the clip's median distance
  /// between neighbours (and 0.15).
  double min_area_fraction = 0.3, area_jump = 1.8, shape_factor = 4;
  /// auto: a person whose centroid lies farther than this fraction of the
  /// clip's median height from where its two neighbours put it (and twice
  /// as far as they are apart) is abnormal.
  double position_jump = 0.5;
  /// The person's own motion (without a reference, RepairClip's `reference`
  /// null, or where the reference matches a gap poorly,
  /// RepairOptions::own_motion_from): the runs of good frames either side of
  /// the gap, up to this many frames each (OwnMotion).
  int self_window = 60;
  /// A damaged frame (named missing, or found so, but present and not
  /// blank) is replaced around the person only: the repaired person over
  /// the median background inside the person's region (the repaired mask
  /// and the frame's own silhouette, widened), the frame as it is
  /// elsewhere (its light, grain and anyone else in it). Off: the whole
  /// repaired frame.
  bool keep_damaged_background = true;
  /// Frames sampled over the clip for its median background.
  int background_samples = 60;
  /// The person repaired when the masks are extracted from a clip with
  /// several people: with `person_id` >= 0 or `person_seed` set, everyone is
  /// tracked against the clip's median (segment/tracks.h: the ids of
  /// `cmotion silhouettes --all --method median`) and that track is taken,
  /// by its id or by a point on them in frame `person_frame` (-1: the frame
  /// before the first gap named, or the clip's first). Their masks are then
  /// the track's, and only frames within its span are theirs to repair
  /// (auto). Neither: each frame's largest foreground component.
  int person_id = -1;
  cv::Point person_seed{-1, -1};
  int person_frame = -1;
  /// A CheckError naming the field out of range.
  void Check() const;
};

}  // namespace cmotion
