// Video files in and out: reading through OpenCV's videoio (FFmpeg), writing
// MP4/AVI through OpenCV and GIF through giflib. Outputs are written under a
// temporary name and renamed on Finish().
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

/// True when `path` names a video file cmotion reads or writes (by extension:
/// .mp4, .avi, .mov, .mkv, .gif, ...).
bool IsVideoPath(const std::filesystem::path& path);

/// Frames of a video file, decoded one at a time.
class VideoReader {
 public:
  /// Throws InputError when the file is missing or cannot be decoded.
  explicit VideoReader(const std::filesystem::path& path);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  /// Next frame as CV_8UC3 BGR; false at the end.
  bool Read(cv::Mat* frame);
  double fps() const { return fps_; }
  /// The container's frame count (may be an estimate; 0 if unknown).
  int frame_count_hint() const { return frame_count_hint_; }
  cv::Size size() const { return size_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path path_;
  double fps_ = 0;
  int frame_count_hint_ = 0;
  cv::Size size_;
};

/// Reads up to `max_frames` frames (all when < 0) of a video file.
std::vector<cv::Mat> ReadVideo(const std::filesystem::path& path, int max_frames = -1,
                               double* fps = nullptr);

/// Writes frames to an .mp4, .avi or .gif file. Frames may be BGR or BGRA;
/// for MP4/AVI alpha is composited over `matte`, for GIF alpha < 128 becomes
/// the transparent colour. Nothing appears at the target until Finish(); an
/// existing file there is replaced by CheckOutputFile's rules (`force`). The
/// file carries cmotion's mark (a GIF comment, an MP4's comment metadata, an
/// AVI's software tag).
class VideoWriter {
 public:
  VideoWriter(const std::filesystem::path& target, double fps,
              const std::vector<std::filesystem::path>& inputs = {}, bool force = false,
              cv::Scalar matte = cv::Scalar(255, 255, 255));
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// All frames must have the size of the first.
  void Write(const cv::Mat& frame);
  /// Closes the file and renames it into place.
  void Finish();
  int frames_written() const { return frames_written_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_written_ = 0;
};

}  // namespace cmotion
