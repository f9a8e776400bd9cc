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
  std::vector<int> index(n);  // point i's sample index in the current frame
  for (int i = 0; i < n; ++i) index[i] = i;
  CorrespondenceOptions discrete = options;
  discrete.subsample = false;
  // Each frame is described once: as the target of one step and the
  // source of the next (and frame 0 as the anchor).
  const DescribedContour first = Describe(contours[0], options);
  DescribedContour current = first;
  for (std::size_t t = 0; t + 1 < contours.size(); ++t) {
    if (mode == ChainMode::kTracked) {
      const Correspondence c = Correspond(frames.back(), contours[t + 1], options);
      frames.push_back(c.target_points);
      continue;
    }
    CMOTION_CHECK_EQ(contours[t + 1].cols(), n) << "chaining own samples needs equal point counts";
    DescribedContour next = Describe(contours[t + 1], options);
    const Correspondence c = Correspond(current, next, discrete);
    for (int i = 0; i < n; ++i) {
      index[i] = c.corrected[index[i]];
      CMOTION_CHECK_GE(index[i], 0);
    }
    if (mode == ChainMode::kOwnSamples) {
      Points2 points(2, n);
      for (int i = 0; i < n; ++i) points.col(i) = contours[t + 1].col(index[i]);
      frames.push_back(points);
    } else {
      const Correspondence near = CorrespondNear(first, next, index, options);
      const double step = Perimeter(contours[t + 1]) / n;
      for (int i = 0; i < n; ++i) {
        index[i] = static_cast<int>(std::lround(near.target_arc(i) / step)) % n;
      }
      frames.push_back(near.target_points);
    }
    current = std::move(next);
  }
  return frames;
}

}  // namespace cmotion
