// Segmentation-like damage for robustness measurements.
#pragma once

#include <opencv2/core.hpp>

namespace cmotion {

/// Moves the boundary of `mask` (CV_8UC1 0/255) in or out by a smooth
/// random amount of at most `amplitude` pixels, deterministically from
/// `seed`, like the blotchy edge of a background subtraction.
cv::Mat JitterMaskBoundary(const cv::Mat& mask, double amplitude, unsigned seed);

}  // namespace cmotion
