#include "cmotion/match/crossed_limbs.h"

#include <algorithm>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/match/correspondence.h"

namespace cmotion {
namespace {

// A figure of a trunk on two legs, the crotch at (60, 80).
cv::Mat TwoLegs() {
  cv::Mat mask = cv::Mat::zeros(140, 120, CV_8UC1);
  cv::rectangle(mask, cv::Rect(30, 10, 61, 71), cv::Scalar(255), -1);  // trunk
  cv::rectangle(mask, cv::Rect(30, 80, 21, 41), cv::Scalar(255), -1);  // left leg
  cv::rectangle(mask, cv::Rect(70, 80, 21, 41), cv::Scalar(255), -1);  // right leg
  return mask;
}

// The figure's colours: a grey trunk, the leg left of x = 60 in `left`,
// the other in `right`.
cv::Mat Colours(const cv::Mat& mask, const cv::Scalar& left, const cv::Scalar& right) {
  cv::Mat image(mask.size(), CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat legs = mask.clone();
  legs.rowRange(0, 81).setTo(0);
  cv::Mat left_leg = legs.clone(), right_leg = legs.clone();
  left_leg.colRange(60, mask.cols).setTo(0);
  right_leg.colRange(0, 60).setTo(0);
  image.setTo(left, left_leg);
  image.setTo(right, right_leg);
  return image;
}

TEST(ConcaveRoots, FindsTheCrotch) {
  const Contour c = ExtractContour(TwoLegs(), {.points = 120});
  const std::vector<int> roots = ConcaveRoots(c, 4, 1.0, 3);
  ASSERT_FALSE(roots.empty());
  // The crotch's two corners, (50, 80) and (70, 80), turn inwards by a
  // right angle each; over ±4 points the deepest turn is between them.
  const Eigen::Vector2d crotch(60, 80);
  double nearest = 1e9;
  for (int r : roots) nearest = std::min(nearest, (c.col(r) - crotch).norm());
  EXPECT_LT(nearest, 8.0);
  // A convex shape has none.
  cv::Mat disc = cv::Mat::zeros(100, 100, CV_8UC1);
  cv::circle(disc, cv::Point(50, 50), 40, cv::Scalar(255), -1);
  EXPECT_TRUE(ConcaveRoots(ExtractContour(disc, {.points = 120}), 4, 1.0, 3).empty());
}

// Roots in the top part of the outline are left out: the crotch, 64% of the
// figure's height down, is kept with the top half skipped; the same figure
// upside down (two arms raised beside a head), its root 36% down, has none.
TEST(ConcaveRoots, SkipsTheTopOfTheOutline) {
  const Contour up = ExtractContour(TwoLegs(), {.points = 120});
  cv::Mat flipped;
  cv::flip(TwoLegs(), flipped, 0);
  const Contour down = ExtractContour(flipped, {.points = 120});
  ASSERT_FALSE(ConcaveRoots(down, 4, 1.0, 3).empty());
  EXPECT_FALSE(ConcaveRoots(up, 4, 1.0, 3, 0.5).empty());
  EXPECT_TRUE(ConcaveRoots(down, 4, 1.0, 3, 0.5).empty());
  EXPECT_FALSE(ConcaveRoots(down, 4, 1.0, 3, 0.3).empty());
}

// The same outline twice, the legs' colours exchanged on the second: the
// identity alignment puts each leg on the same place, the colours say the
// legs swapped. The step moves the lower left leg of a onto the right leg
// of b and the lower right leg onto the left one; with the colours the
// same, it moves nothing.
TEST(SwapCrossedLimbs, FollowsTheColoursOfSwappedLegs) {
  const cv::Mat mask = TwoLegs();
  const Contour c = ExtractContour(mask, {.points = 120});
  const int n = static_cast<int>(c.cols()), u = 2, m = u * n;
  const cv::Scalar red(0, 0, 220), blue(220, 0, 0);
  const ColourRows colour_a = ContourAppearance(c, Colours(mask, red, blue));
  auto dense_colours = [&](const ColourRows& at_samples) {
    ColourRows out(m, at_samples.cols());
    for (int k = 0; k < m; ++k) {
      const int j = k / u;
      const double w = static_cast<double>(k - j * u) / u;
      out.row(k) = (1 - w) * at_samples.row(j) + w * at_samples.row((j + 1) % n);
    }
    return out;
  };
  const Eigen::VectorXd arc = ArcLengths(c);
  const double perimeter = Perimeter(c);
  auto point_at = [&](double dense) {
    double s = std::fmod(dense / m * perimeter, perimeter);
    if (s < 0) s += perimeter;
    return PointAtArc(c, arc, s);
  };
  for (bool swapped : {true, false}) {
    const ColourRows colour_b = dense_colours(
        ContourAppearance(c, Colours(mask, swapped ? blue : red, swapped ? red : blue)));
    auto local = [&](int i, int k) {
      return 3.0 * (colour_a.row(i) - colour_b.row(k)).squaredNorm();
    };
    std::vector<double> pos(n);
    for (int i = 0; i < n; ++i) pos[i] = u * i;
    const std::vector<double> before = pos;
    const std::vector<int> moved =
        SwapCrossedLimbs(c, c, u, colour_a, colour_b, local, {}, {}, &pos);
    if (!swapped) {
      EXPECT_TRUE(moved.empty());
      EXPECT_EQ(pos, before);
      continue;
    }
    EXPECT_FALSE(moved.empty());
    // The points not reported moved keep their positions.
    for (int i = 0; i < n; ++i) {
      const bool reported = std::binary_search(moved.begin(), moved.end(), i);
      if (!reported) {
        EXPECT_EQ(pos[i], before[i]) << "point " << i;
      }
    }
    int lower_leg = 0, crossed = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = c.col(i);
      if (p.y() < 95) continue;  // the lower legs
      ++lower_leg;
      const Eigen::Vector2d q = point_at(pos[i]);
      if ((p.x() < 60) != (q.x() < 60) && q.y() > 81) ++crossed;
    }
    ASSERT_GT(lower_leg, 20);
    EXPECT_GE(crossed, 0.9 * lower_leg) << crossed << " of " << lower_leg;
  }
}

}  // namespace
}  // namespace cmotion
