// Small operations on the person's RGBA layers (CV_8UC4, straight alpha) and
// masks that repair's stages share.
#pragma once

#include <chrono>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

using Clock = std::chrono::steady_clock;

/// Seconds since `t0`.
double Since(Clock::time_point t0);

/// The shape contexts of the contour of `mask` at `points` points (`what`
/// names the mask in errors).
Eigen::MatrixXd HistogramsOf(const cv::Mat& mask, int points, const std::string& what);
/// The same for a clip frame's mask.
Eigen::MatrixXd HistogramsOf(const ClipFrame& frame, int points);

/// The height of the box of `mask`'s pixels over 127 (at least 1), pixels.
double MaskHeight(const cv::Mat& mask);
/// The centroid of `mask`'s nonzero pixels ((0, 0) for none), pixels.
cv::Point2d Centroid(const cv::Mat& mask);
/// The alpha channel of an RGBA layer.
cv::Mat Alpha(const cv::Mat& layer);
/// An RGBA layer moved by `shift` pixels (bilinear; transparent outside).
cv::Mat Shifted(const cv::Mat& layer, cv::Point2d shift);
/// Signed distance to the edge of `mask` (> 0 inside), pixels (CV_32F).
cv::Mat SignedDistance(const cv::Mat& mask);

}  // namespace cmotion::repair
