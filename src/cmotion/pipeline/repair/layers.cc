#include "cmotion/pipeline/repair/layers.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/match/correspondence.h"

namespace cmotion::repair {

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Eigen::MatrixXd HistogramsOf(const cv::Mat& mask, int points, const std::string& what) {
  ContourOptions co;
  co.points = points;
  return Describe(ExtractContour(mask, co, what)).histograms;
}

Eigen::MatrixXd HistogramsOf(const ClipFrame& frame, int points) {
  return HistogramsOf(frame.mask, points, "the mask of frame " + std::to_string(frame.index));
}

double MaskHeight(const cv::Mat& mask) { return std::max(1, cv::boundingRect(mask > 127).height); }

cv::Point2d Centroid(const cv::Mat& mask) {
  const cv::Moments mo = cv::moments(mask, true);
  if (mo.m00 <= 0) return {0, 0};
  return {mo.m10 / mo.m00, mo.m01 / mo.m00};
}

cv::Mat Alpha(const cv::Mat& layer) {
  cv::Mat a;
  cv::extractChannel(layer, a, 3);
  return a;
}

// An RGBA layer moved by `shift` pixels (bilinear; transparent outside).
cv::Mat Shifted(const cv::Mat& layer, cv::Point2d shift) {
  if (std::abs(shift.x) < 1e-3 && std::abs(shift.y) < 1e-3) return layer;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, shift.x, 0, 1, shift.y);
  cv::Mat out;
  cv::warpAffine(layer, out, m, layer.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(0, 0, 0, 0));
  return out;
}

// Signed distance to the edge of `mask` (> 0 inside), pixels.
cv::Mat SignedDistance(const cv::Mat& mask) {
  cv::Mat inside = mask > 127, outside = mask <= 127, din, dout, out;
  cv::distanceTransform(inside, din, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(outside, dout, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  out = din - dout;
  return out;
}

}  // namespace cmotion::repair
