// The person's layers of a gap put over the scene behind them.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

/// The scene behind the person in the gap's frames: the context's
/// background, else M_s's (or M_e's) frame with its person inpainted.
cv::Mat BackgroundFor(const GapContext& context);

/// The layers (RGBA, one per gap frame) composited over `background`, into
/// `result`'s frames, their alpha into its masks.
void Composite(const std::vector<cv::Mat>& layers, const cv::Mat& background, GapResult* result);

}  // namespace cmotion::repair
