#include "cmotion/pipeline/animate/timing.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

// `m` frames of a 16-point ring whose radius grows by one a frame: no
// posture comes back, so the motion is not cyclic.
std::vector<Points2> GrowingRing(int m) {
  std::vector<Points2> frames;
  for (int t = 0; t < m; ++t) {
    Points2 p(2, 16);
    for (int i = 0; i < 16; ++i) {
      const double a = 2 * M_PI * i / 16, r = 20.0 + t;
      p(0, i) = 100 + r * std::cos(a);
      p(1, i) = 100 + r * (1 + 0.3 * t) * std::sin(a);
    }
    frames.push_back(p);
  }
  return frames;
}

// The largest coordinate difference of two blocks of points of one size.
double Apart(const Points2& a, const Points2& b) {
  double most = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    for (int r = 0; r < 2; ++r) most = std::max(most, std::abs(a(r, i) - b(r, i)));
  }
  return most;
}

TEST(TimeMotion, EveryReferenceFrameWithoutTimes) {
  const Timeline timeline = TimeMotion(GrowingRing(6), AnimateOptions{});
  ASSERT_EQ(timeline.size(), 6);
  EXPECT_EQ(timeline.nearest, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(timeline.held_from, -1);
  EXPECT_FALSE(timeline.looped);
}

TEST(TimeMotion, AMotionThatIsNotCyclicIsHeldPastItsEnd) {
  AnimateOptions options;
  options.frames = 10;
  const std::vector<Points2> ring = GrowingRing(6);
  const Timeline timeline = TimeMotion(ring, options);
  ASSERT_EQ(timeline.size(), 10);
  EXPECT_FALSE(timeline.looped);
  EXPECT_EQ(timeline.held_from, 6);
  for (int k = 6; k < 10; ++k) {
    EXPECT_EQ(timeline.nearest[k], 5);
    EXPECT_LT(Apart(timeline.trajectories[k], ring[5]), 1e-9);
  }
}

TEST(TimeMotion, HalfSpeedPlaysTwiceAsManyFrames) {
  AnimateOptions options;
  options.speed = 0.5;
  const std::vector<Points2> ring = GrowingRing(5);
  const Timeline timeline = TimeMotion(ring, options);
  ASSERT_EQ(timeline.size(), 9);
  EXPECT_LT(Apart(timeline.trajectories[1], 0.5 * ring[0] + 0.5 * ring[1]), 1e-9);
  EXPECT_EQ(timeline.held_from, -1);
}

TEST(TimeMotion, NoTravelKeepsTheRootInPlaceHorizontally) {
  std::vector<Points2> ring = GrowingRing(4);
  for (int t = 0; t < 4; ++t) ring[t].row(0).array() += 10.0 * t;
  AnimateOptions options;
  options.travel = 0;
  const Timeline timeline = TimeMotion(ring, options);
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(timeline.root[t].x(), timeline.root[0].x(), 1e-9);
    EXPECT_NEAR(timeline.untravelled[t].x() + timeline.root[0].x(),
                TimeMotion(ring, AnimateOptions{}).root[t].x(), 1e-9);
  }
}

}  // namespace
}  // namespace cmotion
