// The linear baseline, and the fallback of the methods that cannot serve a
// gap: the corresponded contours of the two ends interpolated, each end's
// person carried along them by the same renderer, the two blended; a gap
// with one side held.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

/// Both ends' persons carried along the interpolated contours (`points`
/// points), blended across the gap (BlendAcrossGap): one RGBA layer per gap
/// frame. The context has both ends.
std::vector<cv::Mat> LinearGapLayers(const GapContext& context, int points);

/// Linear between the two ends over the gap's background; a gap with one
/// side held. `result->method` says which.
void FillByLinearOrHold(const GapContext& context, int points, GapResult* result);

}  // namespace cmotion::repair
