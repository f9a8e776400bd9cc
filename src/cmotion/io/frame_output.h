// Where a command's frames go: a folder of PNGs (frame_NNNN.png with the
// person's alpha, mask_NNNN.png) or a video file, written as they come and
// nothing in place until Finish.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/core/parallel.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/video_io.h"

namespace cmotion {

class FrameOutput {
 public:
  /// `target`: a folder (staged; CheckOutputFolder's rules, `force`), or a
  /// .mp4/.avi/.gif file at `fps` (CheckOutputFile's rules, `force`). A folder's PNGs are encoded
  /// on ThreadCount(threads) threads beside the caller, a few queued at most (one thread: each as
  /// it comes); a video's frames in order.
  FrameOutput(const std::filesystem::path& target, const std::vector<std::filesystem::path>& inputs,
              bool force, double fps, int threads);
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;

  /// Frame `index` (CV_8UC4 or CV_8UC3) and its mask (CV_8UC1); a video
  /// takes them in the order given and leaves the mask out.
  void Write(int index, const cv::Mat& frame, const cv::Mat& mask);
  /// Waits for the writes so far (rethrowing a failed one's error).
  void Flush();
  /// Flushes, puts `run_json` in a folder as run.json, and moves the output
  /// into place.
  void Finish(const std::string& run_json);
  bool is_video() const { return video_.has_value(); }

 private:
  std::optional<OutputFolder> folder_;
  std::optional<VideoWriter> video_;
  std::optional<TaskQueue> encoders_;
};

}  // namespace cmotion
