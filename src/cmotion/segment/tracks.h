// Every person in a static-camera video: the foreground's components linked
// from frame to frame into tracks, each frame of a track marked clean or
// not (merged with another person, cut by the border, cut by an occluder,
// a jump in area or position, unseen), so that a caller can take the
// stretches where the silhouette is one whole person.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

struct TrackAllOptions {
  /// Components smaller than this (pixels) are not people.
  int min_area = 150;
  /// Tracks seen in fewer frames are dropped.
  int min_frames = 10;
  /// Farthest a person's centroid may lie from where its track predicts it
  /// (pixels per frame since it was last seen).
  double max_jump = 40;
  /// A silhouette whose area differs from its track's recent median by more
  /// than this factor is not clean there.
  double area_jump = 1.6;
  /// A box within this many pixels of the frame's border is cut by it.
  int border = 2;
  /// A silhouette wider than this times its height is taken for people
  /// side by side (one person walking is about half as wide as tall).
  double group_aspect = 0.8;
  /// Frames a track may go unseen (or merged) and still be resumed.
  int max_missed = 8;
  void Check() const;
};

/// One person's silhouette in one frame: its box in the frame and its mask
/// (CV_8UC1 0/255, the box's size, holes filled); empty when unseen.
struct TrackFrame {
  cv::Rect box;
  cv::Mat mask;
  /// Empty when clean, else why not: "merged", "border", "split", "group",
  /// "area jump", "position jump", "unseen".
  std::string flaw;
  bool clean() const { return flaw.empty(); }
};

struct PersonTrack {
  int id = 0;
  int first = 0;  // the video's frame number of frames[0]
  std::vector<TrackFrame> frames;
  int last() const { return first + static_cast<int>(frames.size()) - 1; }
  int clean_frames() const;
  bool clean() const { return clean_frames() == static_cast<int>(frames.size()); }
  /// The longest run of clean frames within [from, to] (the video's frame
  /// numbers, inclusive); {-1, -2} when there is none.
  std::pair<int, int> LongestCleanRun(int from, int to) const;
  std::pair<int, int> LongestCleanRun() const { return LongestCleanRun(first, last()); }
  /// The union of its boxes.
  cv::Rect Box() const;
  /// Frame `index` (a video frame number) as a full-frame mask of `size`.
  cv::Mat FullMask(int index, cv::Size size) const;
  const TrackFrame& at(int index) const { return frames[index - first]; }
};

/// TrackAll frame by frame: Add() each foreground mask in order, then
/// Finish() once.
class PersonTracker {
 public:
  explicit PersonTracker(const TrackAllOptions& options = {}, int first_index = 0);
  ~PersonTracker();
  PersonTracker(const PersonTracker&) = delete;
  PersonTracker& operator=(const PersonTracker&) = delete;
  void Add(const cv::Mat& foreground);
  std::vector<PersonTrack> Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The tracks of every person in `foreground` (CV_8UC1 0/255 masks, one per
/// frame, one size; frame k has the video's number `first_index` + k), by
/// the order of their first frame. Each frame's components are linked to
/// the tracks whose predicted boxes (last box moved by the recent velocity)
/// they overlap, or whose predicted centroids they lie near: one component
/// on two tracks is a merge (both keep the blob, not clean; neither's
/// motion is updated from it), two components on one track whose predicted
/// box holds them both are one person cut by an occluder ("split"), a
/// component left over starts a track.
std::vector<PersonTrack> TrackAll(const std::vector<cv::Mat>& foreground,
                                  const TrackAllOptions& options = {}, int first_index = 0);

/// The track a user names: `id` >= 0 picks that id; else a `seed` inside
/// the frames picks the track whose silhouette in frame `from` holds it (or
/// lies nearest, within 40 px); else the track with the longest clean run
/// in [from, to]. Throws InputError naming `what` when there is none.
/// `why` says how it was chosen.
const PersonTrack& ChooseTrack(const std::vector<PersonTrack>& tracks, int from, int to, int id,
                               cv::Point seed, std::string* why);

}  // namespace cmotion
