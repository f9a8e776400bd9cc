// A clip's frames by index, read in passes so that a long clip is never
// held in memory.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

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
  /// The folder or video file read.
  const std::filesystem::path& path() const { return path_; }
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

}  // namespace cmotion
