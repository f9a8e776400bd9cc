#include "cmotion/match/trajectories.h"

#include <cmath>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"

namespace cmotion {

namespace {

// The chaining on frames given by `describe(t)` (frame t with its shape
// contexts), each asked for once.
template <class DescribeFn>
std::vector<Points2> Chain(int count, const DescribeFn& describe,
                           const CorrespondenceOptions& options, ChainMode mode) {
  CMOTION_CHECK_GE(count, 1);
  // Frame 0 is the anchor; each later frame is the target of one step and
  // the source of the next.
  const DescribedContour first = describe(0);
  const int n = static_cast<int>(first.points.cols());
  std::vector<Points2> frames = {first.points};
  std::vector<int> index(n);  // point i's sample index in the current frame
  for (int i = 0; i < n; ++i) index[i] = i;
  CorrespondenceOptions discrete = options;
  discrete.subsample = false;
  DescribedContour current = first;
  for (int t = 0; t + 1 < count; ++t) {
    DescribedContour next = describe(t + 1);
    if (mode == ChainMode::kTracked) {
      frames.push_back(Correspond(Describe(frames.back(), options), next, options).target_points);
      continue;
    }
    CMOTION_CHECK_EQ(next.points.cols(), n) << "chaining own samples needs equal point counts";
    const Correspondence c = Correspond(current, next, discrete);
    for (int i = 0; i < n; ++i) {
      index[i] = c.corrected[index[i]];
      CMOTION_CHECK_GE(index[i], 0);
    }
    if (mode == ChainMode::kOwnSamples) {
      Points2 points(2, n);
      for (int i = 0; i < n; ++i) points.col(i) = next.points.col(index[i]);
      frames.push_back(points);
    } else {
      const Correspondence near = CorrespondNear(first, next, index, options);
      const double step = Perimeter(next.points) / n;
      for (int i = 0; i < n; ++i) {
        index[i] = static_cast<int>(std::lround(near.target_arc(i) / step)) % n;
      }
      frames.push_back(near.target_points);
    }
    current = std::move(next);
  }
  return frames;
}

}  // namespace

CorrespondenceOptions TrajectoryCorrespondenceOptions() {
  CorrespondenceOptions options;
  options.turning_weight = 0;
  return options;
}

std::vector<Points2> ChainTrajectories(const std::vector<Contour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode) {
  CMOTION_CHECK(!contours.empty());
  return Chain(
      static_cast<int>(contours.size()), [&](int t) { return Describe(contours[t], options); },
      options, mode);
}

std::vector<Points2> ChainTrajectories(const std::vector<DescribedContour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode) {
  CMOTION_CHECK(!contours.empty());
  return Chain(
      static_cast<int>(contours.size()), [&](int t) { return contours[t]; }, options, mode);
}

}  // namespace cmotion
