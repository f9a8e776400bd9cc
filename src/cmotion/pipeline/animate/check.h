// animate's self-check (pipeline/self_check.h): each frame's silhouette
// measured beside the reference frame it follows.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/io/cropped_masks.h"
#include "cmotion/pipeline/self_check.h"

namespace cmotion {

/// The figures of the reference frames `start` .. `start` + `count` - 1,
/// on `threads` threads.
std::vector<SilhouetteFigures> ReferenceFigures(const CroppedMasks& reference, int start, int count,
                                                int threads);

/// Output frame's `mask` (0/255) measured beside `reference`'s figures.
FrameCheck CheckFrame(const cv::Mat& mask, const SilhouetteFigures& reference);

}  // namespace cmotion
