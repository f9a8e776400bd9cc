#include "cmotion/pipeline/animate/check.h"

#include "cmotion/core/parallel.h"

namespace cmotion {

std::vector<SilhouetteFigures> ReferenceFigures(const CroppedMasks& reference, int start, int count,
                                                int threads) {
  std::vector<SilhouetteFigures> figures(count);
  ParallelFor(
      count, [&](int k) { figures[k] = MeasureSilhouette(reference.Full(start + k)); }, threads);
  return figures;
}

FrameCheck CheckFrame(const cv::Mat& mask, const SilhouetteFigures& reference) {
  return {MeasureSilhouette(mask), reference};
}

}  // namespace cmotion
