// An H.264 .mp4 written through FFmpeg's libraries with x264 at a preset
// that keeps up with the frames (OpenCV's writer runs x264 at its slow
// default, over a third of an animate run's processor time).
#pragma once

#include <filesystem>
#include <memory>

#include <opencv2/core.hpp>

namespace cmotion {

struct H264Options {
  /// x264's speed preset and constant rate factor (lower: better, larger).
  const char* preset = "veryfast";
  int crf = 20;
  /// The container's comment metadata (none when null).
  const char* comment = nullptr;
};

class H264Writer {
 public:
  /// An .mp4 at `path` for frames of `size` at `fps`; null when FFmpeg has
  /// no libx264 encoder (the caller then falls back on another). A frame
  /// of odd width or height is padded by its last column or row (H.264's
  /// 4:2:0 colours need even sizes). Throws std::runtime_error when the
  /// file cannot be opened or written.
  static std::unique_ptr<H264Writer> Open(const std::filesystem::path& path, cv::Size size,
                                          double fps, const H264Options& options = {});
  ~H264Writer();
  H264Writer(const H264Writer&) = delete;
  H264Writer& operator=(const H264Writer&) = delete;

  /// A CV_8UC3 (BGR) frame of the size given to Open.
  void Write(const cv::Mat& bgr);
  /// Flushes the encoder and closes the file.
  void Finish();

 private:
  struct Impl;
  explicit H264Writer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cmotion
