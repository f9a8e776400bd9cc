#include "cmotion/io/frame_output.h"

#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"

namespace cmotion {

FrameOutput::FrameOutput(const std::filesystem::path& target,
                         const std::vector<std::filesystem::path>& inputs, bool force, double fps,
                         int threads) {
  if (IsVideoPath(target)) {
    video_.emplace(target, fps, inputs, force);
    return;
  }
  folder_.emplace(target, inputs, force);
  const int count = ThreadCount(threads);
  if (count > 1) encoders_.emplace(count, 2 * count);
}

FrameOutput::~FrameOutput() = default;

void FrameOutput::Write(int index, const cv::Mat& frame, const cv::Mat& mask) {
  if (video_) {
    video_->Write(frame);
    return;
  }
  // (Copied when written later: a caller may reuse its images.)
  auto write = [dir = folder_->staging(), index, frame = encoders_ ? frame.clone() : frame,
                mask = encoders_ ? mask.clone() : mask] {
    WritePng(dir / FrameName(index), frame);
    WritePng(dir / MaskName(index), mask);
  };
  if (encoders_)
    encoders_->Submit(std::move(write));
  else
    write();
}

void FrameOutput::Flush() {
  if (!encoders_) return;
  const int count = encoders_->threads();
  encoders_->Finish();
  encoders_.emplace(count, 2 * count);
}

void FrameOutput::Finish(const std::string& run_json) {
  if (video_) {
    video_->Finish();
    return;
  }
  if (encoders_) encoders_->Finish();
  WriteFileAtomically(*folder_ / "run.json", run_json.data(), run_json.size());
  folder_->Commit();
}

}  // namespace cmotion
