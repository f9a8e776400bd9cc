// A sequence of silhouettes held cropped to their boxes. A long reference
// held whole is mostly zeros: at 556 x 818 a mask is 0.43 MiB, the person a
// fifth of it, so a 10-minute reference would hold 6.5 GB.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

class CroppedMasks {
 public:
  CroppedMasks() = default;
  /// `count` empty frames, to be given by Set.
  explicit CroppedMasks(int count);
  /// Each of `full` (CV_8UC1, one size) cropped.
  explicit CroppedMasks(const std::vector<cv::Mat>& full);

  /// Frame `i` from its whole mask (CV_8UC1); callers on several threads
  /// set distinct frames. Every frame set must be of one size.
  void Set(int i, const cv::Mat& full);

  int size() const { return static_cast<int>(boxes_.size()); }
  bool empty() const { return boxes_.empty(); }
  /// The frames' size (frame 0's).
  cv::Size frame_size() const { return frame_size_; }
  /// Frame `i` whole again (a new CV_8UC1 mask of frame_size(), zero
  /// outside the box), equal to the mask it was set from.
  cv::Mat Full(int i) const;
  std::vector<cv::Mat> FullAll() const;
  /// The box of frame `i`'s nonzero pixels (empty for an empty mask).
  cv::Rect box(int i) const { return boxes_[i]; }
  /// Bytes of pixels held.
  std::size_t bytes() const;

 private:
  cv::Size frame_size_;
  std::vector<cv::Size> sizes_;
  std::vector<cv::Rect> boxes_;
  std::vector<cv::Mat> crops_;
};

}  // namespace cmotion
