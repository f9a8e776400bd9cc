#include "cmotion/match/shape_distance.h"

#include <gtest/gtest.h>

#include "cmotion/contour/contour.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

Contour FigureContour(const char* motion, int frame, int points = 100) {
  puppet::SequenceOptions o;
  o.motion = motion;
  o.frames = frame + 1;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  cv::Mat mask;
  puppet::RenderPose(seq.poses[frame], o.render, nullptr, &mask);
  ContourOptions co;
  co.points = points;
  return ExtractContour(mask, co);
}

TEST(ShapeDistance, ZeroForIdenticalAndSimilarCopies) {
  const Contour a = FigureContour("walk", 3);
  EXPECT_NEAR(ShapeDistance(a, a), 0.0, 1e-6);
  const Contour moved = (1.7 * a).colwise() + Eigen::Vector2d(30, -12);
  EXPECT_NEAR(ShapeDistance(a, moved), 0.0, 1e-6);  // single-precision χ² sums
}

TEST(ShapeDistance, SymmetricAndOrdersPosturesBySimilarity) {
  const Contour stand = FigureContour("squat", 0);
  const Contour slight = FigureContour("squat", 2);
  const Contour deep = FigureContour("squat", 12);
  EXPECT_NEAR(ShapeDistance(stand, deep), ShapeDistance(deep, stand), 1e-12);
  EXPECT_LT(ShapeDistance(stand, slight), ShapeDistance(stand, deep));
  EXPECT_GT(ShapeDistance(stand, deep), 0.05);
}

TEST(ShapeDistance, DifferentPointCountsUseDummies) {
  const Contour a = FigureContour("walk", 3, 100), b = FigureContour("walk", 3, 120);
  const double d = ShapeDistance(a, b);
  EXPECT_GT(d, 0);
  EXPECT_LT(d, 1.0);
  EXPECT_NEAR(d, ShapeDistance(b, a), 1e-12);
}

}  // namespace
}  // namespace cmotion
