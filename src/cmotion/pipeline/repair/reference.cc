#include "cmotion/pipeline/repair/reference.h"

#include <algorithm>
#include <mutex>
#include <string>

#include <opencv2/core.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/match/shape_distance.h"
#include "cmotion/pipeline/repair/layers.h"

namespace cmotion {

using repair::HistogramsOf;
using repair::MaskHeight;

RepairReference::RepairReference(std::vector<cv::Mat> masks, std::vector<cv::Mat> images,
                                 int points, int threads)
    : masks_(std::move(masks)),
      images_(std::move(images)),
      cache_(std::make_shared<TemplateCache>()) {
  if (masks_.size() < 2) throw InputError("--reference", "needs at least two frames");
  CMOTION_CHECK(images_.empty() || images_.size() == masks_.size());
  const int m = static_cast<int>(masks_.size());
  histograms_.resize(m);
  mirrored_histograms_.resize(m);
  heights_.resize(m);
  ParallelFor(
      m,
      [&](int t) {
        const std::string what = "reference frame " + std::to_string(t);
        histograms_[t] = HistogramsOf(masks_[t], points, what);
        cv::Mat flipped;
        cv::flip(masks_[t], flipped, 1);
        mirrored_histograms_[t] = HistogramsOf(flipped, points, what);
        heights_[t] = MaskHeight(masks_[t]);
      },
      threads);
}

struct RepairReference::TemplateCache {
  std::once_flag once[2];
  Templates templates[2];
};

const RepairReference::Templates& RepairReference::templates(bool mirrored, int threads) const {
  const int o = mirrored ? 1 : 0;
  std::call_once(cache_->once[o], [&] {
    Templates& t = cache_->templates[o];
    const int m = std::min(frames(), 80);
    for (int i = 0; i < m; ++i) {
      t.frames.push_back(static_cast<int>(static_cast<long>(i) * frames() / m));
    }
    t.distances.assign(m, std::vector<double>(m, 0));
    ParallelFor(
        m,
        [&](int i) {
          for (int j = 0; j < m; ++j) {
            if (j != i) {
              t.distances[i][j] = ShapeDistanceFromHistograms(histograms(t.frames[i], mirrored),
                                                              histograms(t.frames[j], mirrored));
            }
          }
        },
        threads);
  });
  return cache_->templates[o];
}

}  // namespace cmotion
