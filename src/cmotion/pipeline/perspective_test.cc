#include "cmotion/pipeline/perspective.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/animate.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

constexpr int kFrames = 24;

Contour ContourOf(const cv::Mat& mask) { return ExtractContour(mask); }

// Frame t of a walker going away from a pinhole camera: `mask` (the walker
// at frame 0's depth) scaled by Shrink(t) about the principal point's x and
// the horizon, 40 px above the image.
double Shrink(int t) { return 1 / (1 + 0.016 * t); }  // a steady pace away
constexpr double kHorizon = -40;
cv::Mat Recede(const cv::Mat& mask, int t) {
  const double k = Shrink(t), cx = 0.5 * mask.cols;
  const cv::Mat warp = (cv::Mat_<double>(2, 3) << k, 0, (1 - k) * cx, 0, k, (1 - k) * kHorizon);
  cv::Mat out;
  cv::warpAffine(mask, out, warp, mask.size(), cv::INTER_LINEAR);
  return out > 127;
}

puppet::SequenceOptions Walk(const std::string& motion, const std::string& body) {
  puppet::SequenceOptions o;
  o.motion = motion;
  o.body = puppet::BodyPreset(body);
  if (body != "adult") o.root_from = puppet::BodyPreset("adult");
  o.frames = kFrames;
  o.timing.travel = 0.5;
  o.render.background = puppet::Background::kPlain;
  return o;
}

std::vector<cv::Mat> Masks(const puppet::SequenceOptions& o, std::vector<cv::Mat>* images) {
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  std::vector<cv::Mat> masks(kFrames);
  images->resize(kFrames);
  for (int t = 0; t < kFrames; ++t)
    puppet::RenderPose(seq.poses[t], o.render, &(*images)[t], &masks[t]);
  return masks;
}

// The reference trajectories as animate chains them (masks alone).
std::vector<Points2> Trajectories(const std::vector<cv::Mat>& masks) {
  CorrespondenceOptions chaining = TrajectoryCorrespondenceOptions();
  chaining.appearance_weight = 0;
  std::vector<DescribedContour> described;
  for (const cv::Mat& m : masks) described.push_back(Describe(ExtractContour(m), chaining));
  return ChainTrajectories(described, chaining, ChainMode::kAnchored);
}

TEST(Perspective, RecoversARecedingWalkersDrift) {
  std::vector<cv::Mat> images;
  const std::vector<cv::Mat> masks = Masks(Walk("walk", "adult"), &images);
  std::vector<cv::Mat> receding;
  for (int t = 0; t < kFrames; ++t) receding.push_back(Recede(masks[t], t));
  const std::vector<Points2> traj = Trajectories(receding);
  const PerspectiveTrend trend = FitPerspective(traj, 0.5 * masks[0].cols);
  ASSERT_TRUE(trend.applied);
  EXPECT_NEAR(trend.TotalChange(), Shrink(kFrames - 1), 0.03);
  EXPECT_GT(trend.fit, 0.8);
  EXPECT_NEAR(trend.centre.x(), 0.5 * masks[0].cols, 1e-9);
  EXPECT_NEAR(trend.centre.y(), kHorizon, 15);
  // The drift removed: each frame as tall as the walker's own and on its
  // ground line.
  for (int t = 0; t < kFrames; t += 4) {
    const Points2 fixed = RemovePerspective(trend, t, traj[t]);
    const Contour own = ContourOf(masks[t]);
    EXPECT_NEAR(ContourHeight(fixed), ContourHeight(own), 0.03 * ContourHeight(own)) << t;
    EXPECT_NEAR(fixed.row(1).maxCoeff(), own.row(1).maxCoeff(), 3.0) << t;
    // And back.
    EXPECT_LT((RestorePerspective(trend, t, fixed) - traj[t]).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Perspective, NoMotionOfTheFigureLooksLikeDepth) {
  // Squats and bends lower the top of the figure, raised arms raise it, a
  // jump lifts the feet: none of it is taken for depth.
  for (const std::string& motion : puppet::MotionNames()) {
    std::vector<cv::Mat> images;
    const std::vector<cv::Mat> masks = Masks(Walk(motion, "adult"), &images);
    const PerspectiveTrend trend = FitPerspective(Trajectories(masks), 0.5 * masks[0].cols);
    EXPECT_FALSE(trend.applied) << motion << ": change " << trend.TotalChange() << ", fit "
                                << trend.fit << ", ground " << trend.ground_drift;
    const Points2 p = Points2::Random(2, 5);
    EXPECT_EQ(RemovePerspective(trend, 3, p), p);
  }
}

TEST(Perspective, AnimateKeepsThePhotoOnItsGroundAsTheReferenceRecedes) {
  std::vector<cv::Mat> ref_images, truth_images;
  const std::vector<cv::Mat> ref = Masks(Walk("walk", "adult"), &ref_images);
  const std::vector<cv::Mat> truth = Masks(Walk("walk", "child"), &truth_images);
  std::vector<cv::Mat> receding;
  for (int t = 0; t < kFrames; ++t) receding.push_back(Recede(ref[t], t));
  auto iou = [&](bool perspective, bool recede) {
    AnimateOptions o;
    o.perspective = perspective;
    const AnimateResult r = Animate(truth_images[0], truth[0], recede ? receding : ref, {}, o);
    EXPECT_EQ(r.perspective.applied, perspective && recede);
    double sum = 0;
    for (int t = 1; t < kFrames; ++t) sum += CompareMasks(r.masks[t], truth[t]).iou;
    return sum / (kFrames - 1);
  };
  const double walking = iou(true, false), kept = iou(false, true), removed = iou(true, true);
  EXPECT_LT(kept, walking - 0.15);
  EXPECT_GT(removed, walking - 0.05);
  std::printf("walk %.3f, receding kept %.3f, removed %.3f\n", walking, kept, removed);
}

}  // namespace
}  // namespace cmotion
