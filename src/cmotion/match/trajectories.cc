#include "cmotion/match/trajectories.h"

#include <cmath>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"

namespace cmotion {

std::vector<Points2> ChainTrajectories(const std::vector<Contour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode) {
  CMOTION_CHECK(!contours.empty());
  const int n = static_cast<int>(contours[0].cols());
  std::vector<Points2> frames = {contours[0]};
  std::vector<int> index(n);  // kOwnSamples: point i's sample index in the current frame
  for (int i = 0; i < n; ++i) index[i] = i;
  for (std::size_t t = 0; t + 1 < contours.size(); ++t) {
    if (mode == ChainMode::kOwnSamples) {
      CMOTION_CHECK_EQ(contours[t + 1].cols(), n) << "own-sample chaining needs equal counts";
      CorrespondenceOptions discrete = options;
      discrete.subsample = false;
      const Correspondence c = Correspond(contours[t], contours[t + 1], discrete);
      Points2 next(2, n);
      for (int i = 0; i < n; ++i) {
        index[i] = c.corrected[index[i]];
        CMOTION_CHECK_GE(index[i], 0);
        next.col(i) = contours[t + 1].col(index[i]);
      }
      frames.push_back(next);
    } else if (mode == ChainMode::kAnchored) {
      CMOTION_CHECK_EQ(contours[t + 1].cols(), n) << "anchored chaining needs equal counts";
      CorrespondenceOptions discrete = options;
      discrete.subsample = false;
      const Correspondence c = Correspond(contours[t], contours[t + 1], discrete);
      for (int i = 0; i < n; ++i) {
        index[i] = c.corrected[index[i]];
        CMOTION_CHECK_GE(index[i], 0);
      }
      const Correspondence near = CorrespondNear(contours[0], contours[t + 1], index, options);
      const double step = Perimeter(contours[t + 1]) / n;
      for (int i = 0; i < n; ++i) {
        index[i] = static_cast<int>(std::lround(near.target_arc(i) / step)) % n;
      }
      frames.push_back(near.target_points);
    } else {
      const Correspondence c = Correspond(frames.back(), contours[t + 1], options);
      frames.push_back(c.target_points);
    }
  }
  return frames;
}

}  // namespace cmotion
