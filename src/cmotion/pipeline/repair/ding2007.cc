#include "cmotion/pipeline/repair/ding2007.h"

#include <algorithm>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include "cmotion/manifold/isomap_lle.h"

namespace cmotion::repair {

std::vector<int> DingSequence(const GapContext& context, const RepairReference& reference,
                              bool mirrored, int count) {
  const int m = reference.frames();
  const cv::Size cell(24, 48);
  Eigen::MatrixXd x(cell.area(), m + 2);
  auto column = [&](const cv::Mat& mask, bool flip, int col) {
    cv::Mat mk = mask > 127;
    if (flip) cv::flip(mk, mk, 1);
    const cv::Rect box = cv::boundingRect(mk);
    cv::Mat small;
    cv::resize(mk(box), small, cell, 0, 0, cv::INTER_AREA);
    for (int y = 0; y < cell.height; ++y) {
      for (int xx = 0; xx < cell.width; ++xx) {
        x(y * cell.width + xx, col) = small.at<uchar>(y, xx) / 255.0;
      }
    }
  };
  for (int t = 0; t < m; ++t) column(reference.masks()[t], mirrored, t);
  column(context.before[0].mask, false, m);
  column(context.after[0].mask, false, m + 1);
  const Neighbourhoods nb = NearestNeighbours(x, std::min(8, m));
  const Eigen::MatrixXd y = LleEmbedding(x, nb, 2);
  auto nearest = [&](const Eigen::Vector2d& p) {
    int best = 0;
    for (int t = 1; t < m; ++t) {
      if ((y.col(t) - p).squaredNorm() < (y.col(best) - p).squaredNorm()) best = t;
    }
    return best;
  };
  const Eigen::Vector2d ys = y.col(m), ye = y.col(m + 1);
  std::vector<int> seq = {nearest(ys)};
  for (int k = 1; k <= count; ++k) seq.push_back(nearest(ys + (ye - ys) * (k / (count + 1.0))));
  return seq;
}

}  // namespace cmotion::repair
