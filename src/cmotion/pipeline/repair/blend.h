// The blend of two renderings of the person across a gap: by their signed
// distances, the colours of the one weighing more.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

/// Two RGBA layers (CV_8UC4, straight alpha) blended, `b` weighing `w`: both
/// moved to their weighted mean centroid, the mask the weighted mean of
/// their signed distances, the colours those of the layer weighing more
/// where it covers, else of the other (inpainted where neither does): a
/// cross-fade of two renderings whose limbs lie apart shows both limbs.
cv::Mat BlendLayers(const cv::Mat& a, const cv::Mat& b, double w);

/// Two renderings of the person across a gap blended: `forward[k]` and
/// `backward[k]` (CV_8UC4, straight alpha) for gap frame k, the backward
/// one weighing (k + 1) / (count + 1) (BlendLayers). Returns CV_8UC4
/// layers.
std::vector<cv::Mat> BlendAcrossGap(const std::vector<cv::Mat>& forward,
                                    const std::vector<cv::Mat>& backward);

}  // namespace cmotion
