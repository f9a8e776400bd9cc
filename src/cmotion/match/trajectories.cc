#include "cmotion/match/trajectories.h"

#include <algorithm>
#include <cmath>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/parallel.h"
#include "cmotion/match/shape_context.h"

namespace cmotion {

namespace {

// The chaining through `described` (each frame with its shape contexts).
std::vector<Points2> Chain(const std::vector<DescribedContour>& described,
                           const CorrespondenceOptions& options, ChainMode mode, int threads) {
  const int count = static_cast<int>(described.size());
  CMOTION_CHECK_GE(count, 1);
  // Frame 0 is the anchor; each later frame is the target of one step and
  // the source of the next.
  const DescribedContour& first = described[0];
  const int n = static_cast<int>(first.points.cols());
  std::vector<Points2> frames = {first.points};
  std::vector<int> index(n);  // point i's sample index in the current frame
  for (int i = 0; i < n; ++i) index[i] = i;
  CorrespondenceOptions discrete = options;
  discrete.subsample = false;
  if (mode == ChainMode::kTracked) {
    for (int t = 0; t + 1 < count; ++t) {
      frames.push_back(
          Correspond(Describe(frames.back(), options), described[t + 1], options).target_points);
    }
    return frames;
  }
  // Own samples and anchored: the steps' matches between consecutive frames
  // depend on the two frames alone, so they are made on every core, a few
  // ahead of the chaining through them (and the anchored re-alignment,
  // which follows the chain), which takes each in order as it is ready.
  for (const DescribedContour& d : described) {
    CMOTION_CHECK_EQ(d.points.cols(), n) << "chaining own samples needs equal point counts";
  }
  const int window = 4 * ThreadCount(threads);
  std::vector<std::vector<int>> steps(window);
  OrderedParallelFor(
      count - 1, window,
      [&](int t) {
        steps[t % window] = Correspond(described[t], described[t + 1], discrete).corrected;
      },
      [&](int t) {
        const std::vector<int>& step = steps[t % window];
        const DescribedContour& next = described[t + 1];
        for (int i = 0; i < n; ++i) {
          index[i] = step[index[i]];
          CMOTION_CHECK_GE(index[i], 0);
        }
        if (mode == ChainMode::kOwnSamples) {
          Points2 points(2, n);
          for (int i = 0; i < n; ++i) points.col(i) = next.points.col(index[i]);
          frames.push_back(points);
        } else {
          const Correspondence near = CorrespondNear(first, next, index, options);
          const double arc_step = Perimeter(next.points) / n;
          for (int i = 0; i < n; ++i) {
            index[i] = static_cast<int>(std::lround(near.target_arc(i) / arc_step)) % n;
          }
          frames.push_back(near.target_points);
        }
      },
      threads);
  return frames;
}

}  // namespace

CorrespondenceOptions TrajectoryCorrespondenceOptions() {
  CorrespondenceOptions options;
  options.turning_weight = 0;
  options.gap_open = 0;
  options.swap_limbs = false;
  return options;
}

std::vector<Points2> ChainTrajectories(const std::vector<Contour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode) {
  CMOTION_CHECK(!contours.empty());
  std::vector<DescribedContour> described(contours.size());
  ParallelFor(static_cast<int>(contours.size()),
              [&](int t) { described[t] = Describe(contours[t], options); });
  return Chain(described, options, mode, 0);
}

std::vector<Points2> ChainTrajectories(const std::vector<DescribedContour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode,
                                       int threads) {
  CMOTION_CHECK(!contours.empty());
  return Chain(contours, options, mode, threads);
}

void SmoothAlongContours(std::vector<Points2>* trajectories, const std::vector<Contour>& contours,
                         double sigma) {
  CMOTION_CHECK(sigma >= 0) << "SmoothAlongContours: sigma";
  std::vector<Points2>& traj = *trajectories;
  const int frames = static_cast<int>(traj.size());
  CMOTION_CHECK_EQ(static_cast<int>(contours.size()), frames);
  if (sigma == 0 || frames < 3) return;
  const int n = static_cast<int>(traj[0].cols());
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  // Contour vertices searched on each side of a point's nearest one.
  constexpr int kReach = 5;
  std::vector<Points2> out = traj;
  for (int t = 1; t < frames; ++t) {
    const int r_t = std::min({radius, t, frames - 1 - t});
    if (r_t == 0) continue;
    Points2 mean = Points2::Zero(2, n);
    double weights = 0;
    for (int r = -r_t; r <= r_t; ++r) {
      const double w = std::exp(-0.5 * r * r / (sigma * sigma));
      mean += w * traj[t + r];
      weights += w;
    }
    mean /= weights;
    const Contour& contour = contours[t];
    const int m = static_cast<int>(contour.cols());
    CMOTION_CHECK_GE(m, 2 * kReach + 1);
    const Eigen::VectorXd arc = ArcLengths(contour);
    const Points2 chords = ChordTangents(contour, 2);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = traj[t].col(i);
      Eigen::Index nearest = 0;
      (contour.colwise() - p).colwise().squaredNorm().minCoeff(&nearest);
      const int k = static_cast<int>(nearest);
      Eigen::Vector2d along = chords.col(k);
      if (along.norm() == 0) continue;
      along.normalize();
      const Eigen::Vector2d moved = p + along * along.dot(mean.col(i) - p);
      const double s =
          ProjectToPolygon(contour, arc, moved, CyclicIndex(k - kReach, m), 2 * kReach);
      out[t].col(i) = PointAtArc(contour, arc, s);
    }
  }
  traj = std::move(out);
}

}  // namespace cmotion
