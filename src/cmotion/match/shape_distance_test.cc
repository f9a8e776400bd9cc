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
  // Measured 0.115 and 0.994: a deep squat is nearly as far as two shapes
  // get (each direction's mean χ² is at most 1).
  EXPECT_LT(ShapeDistance(stand, slight), 0.15);
  EXPECT_GT(ShapeDistance(stand, deep), 0.9);
  EXPECT_LE(ShapeDistance(stand, deep), 2.0);
}

TEST(ShapeDistance, DifferentPointCountsUseDummies) {
  const Contour a = FigureContour("walk", 3, 100), b = FigureContour("walk", 3, 120);
  // One shape at 100 and 120 points: every point of A has a partner; 20 of
  // B's are left on dummies at cost 1 each, so D = (mean χ² of A's matches)
  // + (Σ χ² of B's 100 matched + 20) / 120 >= 20 / 120, plus the matched
  // costs of one outline resampled (measured 0.073 above the bound).
  const double d = ShapeDistance(a, b);
  EXPECT_GE(d, 20.0 / 120);
  EXPECT_LT(d, 20.0 / 120 + 0.1);
  EXPECT_NEAR(d, ShapeDistance(b, a), 1e-12);
}

}  // namespace
}  // namespace cmotion
