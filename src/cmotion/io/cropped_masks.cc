#include "cmotion/io/cropped_masks.h"

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"

namespace cmotion {

CroppedMasks::CroppedMasks(int count) : sizes_(count), boxes_(count), crops_(count) {}

CroppedMasks::CroppedMasks(const std::vector<cv::Mat>& full)
    : CroppedMasks(static_cast<int>(full.size())) {
  for (int i = 0; i < size(); ++i) Set(i, full[i]);
}

void CroppedMasks::Set(int i, const cv::Mat& full) {
  CMOTION_CHECK(i >= 0 && i < size() && full.type() == CV_8UC1) << "CroppedMasks::Set";
  sizes_[i] = full.size();
  boxes_[i] = cv::boundingRect(full);
  crops_[i] = full(boxes_[i]).clone();
  if (i == 0) frame_size_ = full.size();
}

cv::Mat CroppedMasks::Full(int i) const {
  CMOTION_CHECK(i >= 0 && i < size()) << "CroppedMasks::Full";
  CMOTION_CHECK(sizes_[i] == frame_size_) << "CroppedMasks: masks of different sizes";
  cv::Mat out = cv::Mat::zeros(frame_size_, CV_8UC1);
  if (!crops_[i].empty()) crops_[i].copyTo(out(boxes_[i]));
  return out;
}

std::vector<cv::Mat> CroppedMasks::FullAll() const {
  std::vector<cv::Mat> out;
  out.reserve(size());
  for (int i = 0; i < size(); ++i) out.push_back(Full(i));
  return out;
}

std::size_t CroppedMasks::bytes() const {
  std::size_t total = 0;
  for (const cv::Mat& c : crops_) total += c.total();
  return total;
}

}  // namespace cmotion
