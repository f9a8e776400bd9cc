#include "cmotion/contour/contour.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

cv::Mat RectMask(int x, int y, int w, int h) {
  cv::Mat m(100, 120, CV_8UC1, cv::Scalar(0));
  m(cv::Rect(x, y, w, h)).setTo(255);
  return m;
}

TEST(Contour, RectangleOutlineFollowsThePixelEdges) {
  ContourOptions o;
  o.smoothing_sigma = 0;
  const Contour c = ExtractBoundary(RectMask(20, 10, 40, 30), o);
  // Corners are cut by the half-pixel offset of a diagonal step, so the
  // area is a little under 40 x 30 and the perimeter a little under 140.
  EXPECT_GT(SignedArea2(c), 0);
  EXPECT_NEAR(0.5 * SignedArea2(c), 40 * 30, 6);
  EXPECT_NEAR(Perimeter(c), 140, 3);
  // Starts at the top edge (y = 10), leftmost.
  EXPECT_NEAR(c(1, 0), 10.0, 1e-9);
  EXPECT_LT(c(0, 0), 22.0);
  for (int i = 0; i < c.cols(); ++i) {
    EXPECT_GE(c(0, i), 20.0 - 1e-9);
    EXPECT_LE(c(0, i), 60.0 + 1e-9);
    EXPECT_GE(c(1, i), 10.0 - 1e-9);
    EXPECT_LE(c(1, i), 40.0 + 1e-9);
  }
}

TEST(Contour, ResamplingIsUniformInArcLength) {
  const Contour raw = ExtractBoundary(RectMask(20, 10, 40, 30), {});
  const Contour c = ResampleClosed(raw, 200);
  ASSERT_EQ(c.cols(), 200);
  const double spacing = Perimeter(raw) / 200;
  for (int i = 0; i < 200; ++i) {
    // Chords on a rectangle equal the arc spacing except across corners.
    const double chord = (c.col((i + 1) % 200) - c.col(i)).norm();
    EXPECT_GT(chord, 0.7 * spacing);
    EXPECT_LT(chord, 1.0001 * spacing);
  }
}

TEST(Contour, LargestComponentWinsAndHolesAreIgnored) {
  cv::Mat m = RectMask(10, 10, 50, 50);
  m(cv::Rect(25, 25, 10, 10)).setTo(0);  // a hole
  m(cv::Rect(80, 80, 5, 5)).setTo(255);  // a speck
  const Contour c = ExtractBoundary(m, {});
  EXPECT_NEAR(0.5 * SignedArea2(c), 2500, 20);
  EXPECT_LT(c.row(0).maxCoeff(), 61);
}

TEST(Contour, EmptyAndTinyMasksAreInputErrors) {
  cv::Mat empty(50, 50, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(ExtractContour(empty, {}, "m.png"), InputError);
  cv::Mat tiny = empty.clone();
  tiny(cv::Rect(3, 3, 3, 3)).setTo(255);
  try {
    ExtractContour(tiny, {}, "m.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.subject(), "m.png");
  }
}

TEST(Contour, RegionTouchingTheBorderCloses) {
  const Contour c = ExtractBoundary(RectMask(0, 0, 30, 20), {});
  EXPECT_NEAR(0.5 * SignedArea2(c), 600, 10);
}

// A region moved within the frame gives the same outline moved (the
// labelling and tracing run on the box around the foreground).
TEST(Contour, MovedRegionGivesTheMovedOutline) {
  cv::Mat a(90, 110, CV_8UC1, cv::Scalar(0));
  cv::ellipse(a, cv::Point(30, 40), cv::Size(18, 11), 25, 0, 360, cv::Scalar(255), cv::FILLED);
  a(cv::Rect(28, 45, 6, 30)).setTo(255);  // a leg down to the lower border
  cv::Mat b(90, 110, CV_8UC1, cv::Scalar(0));
  a(cv::Rect(0, 0, 70, 90)).copyTo(b(cv::Rect(37, 0, 70, 90)));
  const Contour ca = ExtractContour(a, {}), cb = ExtractContour(b, {});
  ASSERT_EQ(ca.cols(), cb.cols());
  EXPECT_LT((cb - ca - Eigen::Vector2d(37, 0).replicate(1, ca.cols())).cwiseAbs().maxCoeff(), 1e-9);
}

// The contour of a puppet frame, filled again, reproduces the mask.
TEST(Contour, RasterizedContourReproducesAFigureMask) {
  puppet::SequenceOptions o;
  o.motion = "jumpingjack";
  o.frames = 8;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  cv::Mat mask;
  puppet::RenderPose(seq.poses[6], o.render, nullptr, &mask);
  ContourOptions co;
  co.points = 600;
  const Contour c = ExtractContour(mask, co);
  // Pixel centres inside: measured IoU 0.997 (7480 pixels against the
  // mask's 7460). OpenCV's fillPoly of the same polygon also fills every
  // pixel its edges touch: 7850 pixels, IoU 0.950.
  EXPECT_GT(CompareMasks(RasterizeContour(c, mask.size()), mask).iou, 0.99);
}

TEST(Contour, RasterizeFillsAPolygonThatOverlapsItselfAsTheUnion) {
  // A square outline followed twice (winding number 2 inside: a part carried
  // over the body with the body's orientation) is filled, not emptied as
  // by the even–odd rule; a square with a second loop over half of it fills
  // the square's area.
  Contour twice(2, 8);
  twice << 10, 30, 30, 10, 10, 30, 30, 10, 10, 10, 30, 30, 10, 10, 30, 30;
  const cv::Mat m = RasterizeContour(twice, cv::Size(40, 40));
  EXPECT_EQ(cv::countNonZero(m), 20 * 20);
  EXPECT_EQ(m.at<uchar>(20, 20), 255);
  Contour over(2, 8);
  over << 10, 30, 30, 10, 10, 20, 20, 10, 10, 10, 30, 30, 10, 10, 30, 30;
  EXPECT_EQ(cv::countNonZero(RasterizeContour(over, cv::Size(40, 40))), 20 * 20);
  // Far outside the image, or straddling it by far: clipped, no overflow.
  EXPECT_EQ(cv::countNonZero(RasterizeContour(twice.array() + 1e12, cv::Size(40, 40))), 0);
  Contour huge(2, 4);
  huge << -1e15, 1e15, 1e15, -1e15, -1e15, -1e15, 1e15, 1e15;
  EXPECT_EQ(cv::countNonZero(RasterizeContour(huge, cv::Size(40, 30))), 40 * 30);
}

TEST(Contour, ArcHelpersAgree) {
  const Contour c = ExtractContour(RectMask(20, 10, 40, 30), {});
  const Eigen::VectorXd arc = ArcLengths(c);
  const double perimeter = Perimeter(c);
  for (double f : {0.0, 0.1, 0.55, 0.99}) {
    const double s = f * perimeter;
    const Eigen::Vector2d p = PointAtArc(c, arc, s);
    double d = 1;
    const double back = ProjectToPolygon(c, arc, p, 0, static_cast<int>(c.cols()), &d);
    EXPECT_LT(d, 1e-9);
    EXPECT_NEAR(back, s, 1e-6);
  }
}

// The vertex of `c` nearest to (x, y).
int NearestVertex(const Contour& c, double x, double y) {
  Eigen::Index best = 0;
  (c.colwise() - Eigen::Vector2d(x, y)).colwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

TEST(Contour, InwardWidthsRunToTheFirstExit) {
  // A U: two bars 10 px wide, 30 px apart, joined by a 12 px base.
  cv::Mat u(100, 120, CV_8UC1, cv::Scalar(0));
  u(cv::Rect(20, 10, 10, 70)).setTo(255);
  u(cv::Rect(60, 10, 10, 70)).setTo(255);
  u(cv::Rect(20, 68, 50, 12)).setTo(255);
  const Contour c = ExtractContour(u, {});
  const Eigen::VectorXd w = InwardWidths(c, u);
  // The bars' outer and inner sides: across one bar, not the gap.
  for (double x : {20.0, 30.0, 60.0, 70.0}) EXPECT_NEAR(w(NearestVertex(c, x, 40)), 10, 0.5) << x;
  // The base's underside and the gap's floor: the base's thickness.
  EXPECT_NEAR(w(NearestVertex(c, 45, 80)), 12, 0.5);
  EXPECT_NEAR(w(NearestVertex(c, 45, 68)), 12, 0.5);
  // A bar's top, 10 px wide: with chords short enough to stay on it, its
  // length down to the base's underside.
  EXPECT_NEAR(InwardWidths(c, u, 1)(NearestVertex(c, 25, 10)), 70, 0.5);
  // A disc: the diameter, wherever the normal is radial.
  cv::Mat disc(100, 100, CV_8UC1, cv::Scalar(0));
  cv::circle(disc, cv::Point(50, 50), 30, cv::Scalar(255), cv::FILLED);
  const Eigen::VectorXd d = InwardWidths(ExtractContour(disc, {}), disc);
  EXPECT_GT(d.minCoeff(), 58);
  EXPECT_LT(d.maxCoeff(), 63);
}

}  // namespace
}  // namespace cmotion
