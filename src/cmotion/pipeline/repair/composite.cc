#include "cmotion/pipeline/repair/composite.h"

#include "cmotion/io/image_io.h"
#include "cmotion/pipeline/animate.h"
#include "cmotion/pipeline/repair/layers.h"

namespace cmotion::repair {

// The layers (one per gap frame) composited over the background.
void Composite(const std::vector<cv::Mat>& layers, const cv::Mat& background, GapResult* result) {
  for (const cv::Mat& layer : layers) {
    result->frames.push_back(CompositeOver(layer, background));
    result->masks.push_back(Alpha(layer) > 127);
  }
}

cv::Mat BackgroundFor(const GapContext& context) {
  if (!context.background.empty()) return context.background;
  const ClipFrame& f = context.before.empty() ? context.after[0] : context.before[0];
  return InpaintBackground(f.image, f.mask);
}

}  // namespace cmotion::repair
