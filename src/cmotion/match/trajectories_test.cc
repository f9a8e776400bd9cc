#include "cmotion/match/trajectories.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cmotion/contour/contour.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

std::vector<Contour> WaveContours(int frames) {
  puppet::SequenceOptions o;
  o.motion = "wave";
  o.frames = frames;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  std::vector<Contour> contours;
  for (const puppet::Pose& pose : seq.poses) {
    cv::Mat mask;
    puppet::RenderPose(pose, o.render, nullptr, &mask);
    contours.push_back(ExtractContour(mask));
  }
  return contours;
}

TEST(Trajectories, OwnSamplesStayOnEachFramesSamples) {
  const std::vector<Contour> contours = WaveContours(4);
  const auto traj = ChainTrajectories(contours, {}, ChainMode::kOwnSamples);
  ASSERT_EQ(traj.size(), 4u);
  for (std::size_t t = 0; t < traj.size(); ++t) {
    ASSERT_EQ(traj[t].cols(), contours[t].cols());
    for (Eigen::Index i = 0; i < traj[t].cols(); ++i) {
      const double nearest = (contours[t].colwise() - traj[t].col(i)).colwise().norm().minCoeff();
      EXPECT_LT(nearest, 1e-9);
    }
  }
  EXPECT_LT((traj[0] - contours[0]).norm(), 1e-12);
}

TEST(Trajectories, TrackedPointsLieOnEachFramesContour) {
  const std::vector<Contour> contours = WaveContours(4);
  const auto traj = ChainTrajectories(contours, {}, ChainMode::kTracked);
  ASSERT_EQ(traj.size(), 4u);
  for (std::size_t t = 1; t < traj.size(); ++t) {
    const Eigen::VectorXd arc = ArcLengths(contours[t]);
    for (Eigen::Index i = 0; i < traj[t].cols(); ++i) {
      double d = 0;
      ProjectToPolygon(contours[t], arc, traj[t].col(i), 0, static_cast<int>(contours[t].cols()),
                       &d);
      EXPECT_LT(d, 1e-6);
    }
  }
}

// A motion that comes back to its first pose: anchored chaining re-aligns
// every frame against frame 0, so the points come back to where they
// started; chaining alone carries the frame-to-frame errors along.
TEST(Trajectories, AnchoredPointsReturnWithThePose) {
  std::vector<Contour> contours = WaveContours(7);
  contours.push_back(contours[0]);
  const double spacing = Perimeter(contours[0]) / contours[0].cols();
  auto returned = [&](ChainMode mode) {
    const auto traj = ChainTrajectories(contours, {}, mode);
    int back = 0;
    for (Eigen::Index i = 0; i < contours[0].cols(); ++i) {
      back += (traj.back().col(i) - contours[0].col(i)).norm() <= spacing;
    }
    return static_cast<double>(back) / static_cast<double>(contours[0].cols());
  };
  const double anchored = returned(ChainMode::kAnchored);
  const double own = returned(ChainMode::kOwnSamples);
  EXPECT_GE(anchored, 0.97) << "own samples " << own;
  EXPECT_GE(anchored, own);
}

// A circle of m vertices, and n points on it `offset` vertices along from
// vertex 2i.
Contour Circle(int m) {
  Contour c(2, m);
  for (int j = 0; j < m; ++j) {
    const double a = 2 * M_PI * j / m;
    c.col(j) = Eigen::Vector2d(100 + 40 * std::cos(a), 100 + 40 * std::sin(a));
  }
  return c;
}

TEST(Trajectories, SmoothingAlongContoursKeepsSteadyMotionAndRemovesJitter) {
  const int m = 120, n = 60, frames = 12;
  const Contour circle = Circle(m);
  const std::vector<Contour> contours(frames, circle);
  auto points = [&](auto offset_of_frame) {
    std::vector<Points2> traj;
    for (int t = 0; t < frames; ++t) {
      Points2 p(2, n);
      for (int i = 0; i < n; ++i) p.col(i) = circle.col((2 * i + offset_of_frame(t)) % m);
      traj.push_back(p);
    }
    return traj;
  };
  // Points going steadily round (one vertex per frame) stay where they are.
  const std::vector<Points2> steady = points([](int t) { return t; });
  std::vector<Points2> smoothed = steady;
  SmoothAlongContours(&smoothed, contours, 1.0);
  for (int t = 0; t < frames; ++t) {
    EXPECT_LT((smoothed[t] - steady[t]).cwiseAbs().maxCoeff(), 1e-9) << "frame " << t;
  }
  // Points jumping one vertex forward and back every frame settle halfway
  // (within a tenth of a vertex where the whole window fits).
  std::vector<Points2> jitter = points([](int t) { return t % 2; });
  SmoothAlongContours(&jitter, contours, 1.0);
  const double step = (circle.col(1) - circle.col(0)).norm();
  for (int t = 3; t < frames - 3; ++t) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d a = circle.col(2 * i), b = circle.col(2 * i + 1);
      EXPECT_LT((jitter[t].col(i) - 0.5 * (a + b)).norm(), 0.1 * step);
    }
  }
  // Frame 0 and sigma 0 leave the points alone.
  const std::vector<Points2> raw = points([](int t) { return t % 2; });
  EXPECT_EQ((jitter[0] - raw[0]).cwiseAbs().maxCoeff(), 0.0);
  std::vector<Points2> unchanged = raw;
  SmoothAlongContours(&unchanged, contours, 0.0);
  for (int t = 0; t < frames; ++t) EXPECT_EQ((unchanged[t] - raw[t]).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace cmotion
