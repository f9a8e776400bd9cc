#include "cmotion/eval/noise.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

namespace cmotion {

cv::Mat JitterMaskBoundary(const cv::Mat& mask, double jitter, unsigned seed) {
  if (jitter <= 0) return mask;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  cv::Mat noise(mask.size(), CV_32F);
  for (int y = 0; y < noise.rows; ++y) {
    for (int x = 0; x < noise.cols; ++x) noise.at<float>(y, x) = static_cast<float>(u(rng));
  }
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(noise, &lo, &hi);
  noise *= static_cast<float>(jitter / std::max(std::abs(lo), std::abs(hi)));
  cv::Mat inside, outside;
  cv::distanceTransform(mask, inside, cv::DIST_L2, 3);
  cv::distanceTransform(255 - mask, outside, cv::DIST_L2, 3);
  cv::Mat out(mask.size(), CV_8UC1);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      const float signed_dist =
          mask.at<uchar>(y, x) ? inside.at<float>(y, x) - 0.5f : -(outside.at<float>(y, x) - 0.5f);
      out.at<uchar>(y, x) = signed_dist + noise.at<float>(y, x) > 0 ? 255 : 0;
    }
  }
  return out;
}

}  // namespace cmotion
