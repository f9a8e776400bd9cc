#include "cmotion/match/trajectories.h"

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

}  // namespace
}  // namespace cmotion
