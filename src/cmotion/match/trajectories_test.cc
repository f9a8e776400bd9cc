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

}  // namespace
}  // namespace cmotion
