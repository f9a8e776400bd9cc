// repair on a whole clip: a frame folder or a video file read in passes (so
// that a long clip is never held in memory), the person's masks from a
// folder, from the clip's own mask_NNNN.png or extracted against the
// clip's median background, the missing frames given or found, every gap
// filled (pipeline/repair.h), and every frame handed to a sink in order.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair.h"

namespace cmotion {

/// A clip's frames by index: a folder (`frame_NNNN.png`, the number its
/// index, a number absent from the folder a missing frame; other images in
/// natural order) or a video file (every frame present).
class ClipSource {
 public:
  /// Throws InputError when `path` is missing, unreadable or has no frame.
  /// `read_ahead`: ForEach decodes the next frames on a thread of its own
  /// while its caller works on the current one.
  explicit ClipSource(std::filesystem::path path, bool read_ahead = false);
  /// Frames 0..frames()-1 (a folder: one past its largest index).
  int frames() const { return frames_; }
  bool present(int index) const { return present_[index]; }
  double fps() const { return fps_; }
  cv::Size size() const { return size_; }
  /// The frame's own mask file in a folder (empty: none, or a video).
  std::filesystem::path own_mask(int index) const;
  bool has_own_masks() const { return own_masks_; }
  /// Calls `f(index, image)` (CV_8UC3) for every present frame, in order:
  /// one pass over the folder or one decoding of the video. `f` returns
  /// false to stop early. An unreadable frame throws when its turn comes.
  void ForEach(const std::function<bool(int, const cv::Mat&)>& f) const;
  /// One frame (CV_8UC3); a folder reads it, a video seeks by decoding.
  cv::Mat Read(int index) const;

 private:
  // Calls `f` for every present frame from this thread.
  void ForEachHere(const std::function<bool(int, const cv::Mat&)>& f) const;

  std::filesystem::path path_;
  bool read_ahead_ = false;
  bool folder_ = false, own_masks_ = false;
  int frames_ = 0;
  double fps_ = 25;
  cv::Size size_;
  std::vector<bool> present_;
  std::vector<std::filesystem::path> images_, masks_;
};

/// The per-pixel median of `samples` present frames spread evenly over the
/// clip (one pass): a static camera's background when people cross it.
cv::Mat ClipMedian(const ClipSource& clip, int samples);

struct MissingFrame {
  int index = 0;
  /// "absent", "blank", "no mask", "no person", "area jump", "position
  /// jump", "shape outlier", "given".
  std::string reason;
};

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
  void Check() const;
};

struct ClipRepairReport {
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
};

/// Repairs `clip` with `reference` (null: the person's own motion either
/// side of each gap, ClipRepairOptions::self_window) and calls `sink(index, frame, mask,
/// repaired)` for every index 0..frames-1 in order: good frames as they
/// are with their masks, repaired ones filled. Nothing is handed to the sink
/// before every gap is repaired, so bad input throws first. `progress` (may
/// be empty): (done, total) over the frames written.
ClipRepairReport RepairClip(
    const ClipSource& clip, const RepairReference* reference, const ClipRepairOptions& options,
    const std::function<void(int, const cv::Mat&, const cv::Mat&, bool)>& sink,
    const std::function<void(int, int)>& progress = {});

}  // namespace cmotion
