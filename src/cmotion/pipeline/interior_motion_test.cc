#include "cmotion/pipeline/interior_motion.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/render/mesh.h"

namespace cmotion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A textured disc (smoothed noise, radius 60 about (120, 110)) on a plain
// background, 240 by 220, and its mask.
struct Scene {
  cv::Mat image, mask;
};

Scene Disc() {
  Scene s;
  cv::Mat noise(220, 240, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 4.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  s.mask = cv::Mat::zeros(220, 240, CV_8UC1);
  cv::circle(s.mask, cv::Point(120, 110), 60, cv::Scalar(255), cv::FILLED);
  s.image = cv::Mat(220, 240, CV_8UC3, cv::Scalar(200, 200, 200));
  noise.copyTo(s.image, s.mask);
  return s;
}

// The scene moved by the similarity p -> R(angle) (p - c) + c + shift, c
// the disc's centre (pixel-centre coordinates).
Scene Moved(const Scene& s, double angle, const Eigen::Vector2d& shift) {
  const Eigen::Vector2d c(120, 110);
  const double ca = std::cos(angle), sa = std::sin(angle);
  // warpAffine maps array coordinates: array = pixel - 0.5, the same
  // similarity about c - 0.5.
  const Eigen::Vector2d ca_ = c - Eigen::Vector2d(0.5, 0.5);
  cv::Mat m = (cv::Mat_<double>(2, 3) << ca, -sa, ca_.x() - ca * ca_.x() + sa * ca_.y() + shift.x(),
               sa, ca, ca_.y() - sa * ca_.x() - ca * ca_.y() + shift.y());
  Scene out;
  cv::warpAffine(s.image, out.image, m, s.image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(200, 200, 200));
  cv::warpAffine(s.mask, out.mask, m, s.mask.size(), cv::INTER_NEAREST);
  return out;
}

Eigen::Vector2d Similarity(const Eigen::Vector2d& p, double angle, const Eigen::Vector2d& shift) {
  const Eigen::Vector2d c(120, 110);
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r * (p - c) + c + shift;
}

// Points well inside the disc (within 40 px of its centre), on a grid.
Points2 InnerPoints() {
  std::vector<Eigen::Vector2d> p;
  for (int y = -40; y <= 40; y += 10) {
    for (int x = -40; x <= 40; x += 10) {
      if (x * x + y * y <= 40 * 40) p.emplace_back(120.5 + x, 110.5 + y);
    }
  }
  Points2 out(2, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) out.col(i) = p[i];
  return out;
}

// Largest distance between the columns of a and b.
double Worst(const Points2& a, const Points2& b) { return (a - b).colwise().norm().maxCoeff(); }

TEST(InteriorMotion, FlowRecoversATranslationAndARotation) {
  const Scene a = Disc();
  const Points2 p = InnerPoints();
  for (double scale : {1.0, 0.5}) {
    InteriorMotionOptions o;
    o.scale = scale;
    const Eigen::Vector2d shift(6, -4);
    const Scene b = Moved(a, 0, shift);
    const Points2 moved = FlowAt(a.image, a.mask, b.image, b.mask, p, o);
    EXPECT_LT(Worst(moved.colwise() - shift, Points2::Zero(2, p.cols())), 0.6) << scale;
    const double angle = 6 * kPi / 180;
    const Scene c = Moved(a, angle, {0, 0});
    const Points2 turned = p + FlowAt(a.image, a.mask, c.image, c.mask, p, o);
    Points2 expected(2, p.cols());
    for (Eigen::Index i = 0; i < p.cols(); ++i)
      expected.col(i) = Similarity(p.col(i), angle, {0, 0});
    EXPECT_LT(Worst(turned, expected), 0.8) << scale;
  }
}

// A disc turning 3 degrees and moving (3, 1) px a frame, carried over 8
// frames both ways, every point trusted while followed.
TEST(InteriorMotion, CarriedPointsFollowASteadyMotion) {
  const Scene a = Disc();
  std::vector<Scene> frames;
  const double step = 3 * kPi / 180;
  for (int t = 0; t < 8; ++t) frames.push_back(Moved(a, t * step, Eigen::Vector2d(3, 1) * t));
  const Points2 p = InnerPoints();
  for (bool chain : {true, false}) {
    InteriorMotionOptions o;
    o.chain = chain;
    o.scale = 0.5;
    const CarriedPoints carried = CarryByFlow(
        p, 8, [&](int t) { return frames[t].image; }, [&](int t) { return frames[t].mask; }, o, 2);
    ASSERT_EQ(carried.points.size(), 8u);
    EXPECT_EQ(carried.points[0], p);
    for (int t = 1; t < 8; ++t) {
      Points2 expected(2, p.cols());
      for (Eigen::Index i = 0; i < p.cols(); ++i) {
        expected.col(i) = Similarity(p.col(i), t * step, Eigen::Vector2d(3, 1) * t);
      }
      // Chained, each step's error adds up (measured: 0.12 px mean, 0.3 px
      // worst a frame at half size); direct, DIS loses the disc past about
      // 15 degrees and 15 px at half size (frame 5 on), so it is held to
      // the first four frames.
      const double mean = (carried.points[t] - expected).colwise().norm().mean();
      const double worst = Worst(carried.points[t], expected);
      if (chain) {
        EXPECT_LT(mean, 0.15 * t) << t;
        EXPECT_LT(worst, 0.35 * t + 0.2) << t;
      } else if (t <= 4) {
        EXPECT_LT(mean, 0.6) << t;
        EXPECT_LT(worst, 1.5) << t;
      }
      if (chain || t <= 4) {
        for (char ok : carried.trusted[t]) EXPECT_TRUE(ok) << chain << " " << t;
      }
    }
  }
}

// A frame whose silhouette loses its right half: the points there are lost
// from it on when chained (and in that frame alone when direct).
TEST(InteriorMotion, PointsLeavingTheSilhouetteAreLost) {
  const Scene a = Disc();
  std::vector<Scene> frames(5, a);
  frames[2].mask = a.mask.clone();
  frames[2].mask(cv::Rect(125, 0, 115, 220)).setTo(0);
  const Points2 p = InnerPoints();
  for (bool chain : {true, false}) {
    InteriorMotionOptions o;
    o.chain = chain;
    const CarriedPoints carried = CarryByFlow(
        p, 5, [&](int t) { return frames[t].image; }, [&](int t) { return frames[t].mask; }, o, 1);
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      const bool right = p(0, i) > 126;
      EXPECT_EQ(carried.trusted[1][i], 1);
      EXPECT_EQ(carried.trusted[2][i], right ? 0 : 1);
      EXPECT_EQ(carried.trusted[4][i], right && chain ? 0 : 1);
    }
  }
}

// The photo: a disc's contour meshed. The reference shows the same shape
// elsewhere (partners: the contour shifted); its interior moves by `extra`
// while its outline stays: the targets move by the outline's shift plus
// `extra`; a lost point follows the outline alone.
TEST(InteriorMotion, TargetsCarryTheInteriorMotionAndLostPointsFollowTheOutline) {
  ContourOptions co;
  co.points = 120;
  const Scene photo = Disc();
  const Contour s1 = ExtractContour(photo.mask, co);
  const TriangleMesh mesh = TriangulateContour(s1);
  const Eigen::Vector2d offset(50, 20), shift(7, -3), extra(4, 5);
  const Points2 partners0 = s1.colwise() + offset;
  InteriorMotionOptions o;
  o.contour_margin = 6;
  const InteriorTargets targets(mesh, partners0, s1, o);
  const int m = static_cast<int>(targets.vertices().size());
  ASSERT_GT(m, 10);
  for (int k = 0; k < m; ++k) {
    const int v = targets.vertices()[k];
    EXPECT_GE(v, mesh.boundary_handles);
    EXPECT_LT((targets.in_reference().col(k) - mesh.vertices.col(v) - offset).norm(), 1e-6);
  }
  // Frame t: the outline moved by `shift` in the reference and in S_t; the
  // interior by shift + extra; the first point lost.
  const Points2 carried = targets.in_reference().colwise() + (shift + extra);
  std::vector<char> trusted(m, 1);
  trusted.at(0) = 0;
  const Points2 out =
      targets.At(carried, trusted, partners0.colwise() + shift, s1.colwise() + shift);
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector2d rest = mesh.vertices.col(targets.vertices()[k]);
    const Eigen::Vector2d expected = rest + shift + (k == 0 ? Eigen::Vector2d::Zero() : extra);
    EXPECT_LT((out.col(k) - expected).norm(), 1e-6) << k;
  }
}

}  // namespace
}  // namespace cmotion
