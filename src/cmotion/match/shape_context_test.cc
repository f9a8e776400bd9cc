#include "cmotion/match/shape_context.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

Contour Ellipse(int n, double rx, double ry, double cx, double cy, double phase = 0) {
  Contour c(2, n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n + phase;
    c(0, i) = cx + rx * std::cos(t);
    c(1, i) = cy + ry * std::sin(t);
  }
  return c;
}

// An ellipse with Gaussian noise of `sigma` on every point.
Contour NoisyEllipse(int n, double rx, double ry, double cx, double cy, double sigma,
                     unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, sigma);
  Contour c = Ellipse(n, rx, ry, cx, cy);
  for (int i = 0; i < c.cols(); ++i) c.col(i) += Eigen::Vector2d(g(rng), g(rng));
  return c;
}

TEST(ShapeContext, HistogramsAreNormalizedAndInvariantToTranslationAndScale) {
  const Contour a = Ellipse(80, 30, 50, 100, 100);
  const Contour b = (a * 2.5).colwise() + Eigen::Vector2d(-40, 17);
  const Eigen::MatrixXd ha = ShapeContexts(a), hb = ShapeContexts(b);
  ASSERT_EQ(ha.cols(), 2 * 5 * 12);  // image and tangent angles
  for (int i = 0; i < ha.rows(); ++i) EXPECT_NEAR(ha.row(i).sum(), 1.0, 1e-12);
  // Identical but for points exactly on a bin edge, which rounding may put
  // on either side: at most a count or two per histogram.
  EXPECT_LE((ha - hb).cwiseAbs().maxCoeff(), 2.0 / 79 + 1e-12);
  EXPECT_LT(ChiSquaredCosts(ha, hb).diagonal().maxCoeff(), 0.03);
}

// `rows` random normalized histograms of `bins` bins, a fraction `empty` of
// the bins empty.
Eigen::MatrixXd RandomHistograms(int rows, int bins, double empty, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::MatrixXd h(rows, bins);
  for (int i = 0; i < h.size(); ++i) h.data()[i] = u(rng) < empty ? 0.0 : u(rng);
  for (int i = 0; i < rows; ++i) h.row(i) /= h.row(i).sum();
  return h;
}

// Eq. 2 written out directly, against the fast evaluation.
TEST(ShapeContext, ChiSquaredMatchesEquationTwo) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd a = RandomHistograms(7, 20, 0.4, rng);
  const Eigen::MatrixXd b = RandomHistograms(9, 20, 0.4, rng);
  const Eigen::MatrixXd cost = ChiSquaredCosts(a, b);
  for (int i = 0; i < a.rows(); ++i) {
    for (int j = 0; j < b.rows(); ++j) {
      double direct = 0;
      for (int k = 0; k < 20; ++k) {
        const double s = a(i, k) + b(j, k);
        if (s > 0) direct += 0.5 * (a(i, k) - b(j, k)) * (a(i, k) - b(j, k)) / s;
      }
      EXPECT_NEAR(cost(i, j), direct, 1e-6);  // single-precision inner sum
      EXPECT_GE(cost(i, j), -1e-6);
      EXPECT_LE(cost(i, j), 1 + 1e-6);
    }
  }
  EXPECT_LT(ChiSquaredCosts(a, a).diagonal().cwiseAbs().maxCoeff(), 1e-6);
}

// Belongie's histogram written out directly (std::atan2, std::log), against
// the fast binning: by quadrant comparisons (12 bins) or the polynomial
// atan2 (10, 9 bins), each pair once (image angles, even bin counts) or
// from every query (tangent angles, both, odd counts). One reference angle.
Eigen::MatrixXd DirectHistograms(const Contour& p, const ShapeContextOptions& o, bool tangent) {
  const int n = static_cast<int>(p.cols());
  double mean = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) mean += (p.col(i) - p.col(j)).norm();
  mean /= 0.5 * n * (n - 1);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, o.radial_bins * o.angular_bins);
  const int s = o.tangent_span;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d t = p.col((i + s) % n) - p.col((i + n - s) % n);
    const double ref = tangent ? std::atan2(t.y(), t.x()) : 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const Eigen::Vector2d d = p.col(j) - p.col(i);
      const double r = std::log(d.norm() / mean);
      const double lo = std::log(o.r_inner), hi = std::log(o.r_outer);
      if (r >= hi) continue;
      const int rb = std::clamp(static_cast<int>(std::floor((r - lo) / (hi - lo) * o.radial_bins)),
                                0, o.radial_bins - 1);
      double theta = std::atan2(d.y(), d.x()) - ref;
      theta -= 2 * M_PI * std::floor(theta / (2 * M_PI));
      const int ab =
          std::min(o.angular_bins - 1, static_cast<int>(theta / (2 * M_PI) * o.angular_bins));
      h(i, rb * o.angular_bins + ab) += 1;
    }
    h.row(i) /= h.row(i).sum();
  }
  return h;
}

Eigen::MatrixXd DirectHistograms(const Contour& p, const ShapeContextOptions& o) {
  using Angles = ShapeContextOptions::Angles;
  if (o.angles != Angles::kBoth) return DirectHistograms(p, o, o.angles == Angles::kTangent);
  Eigen::MatrixXd h(p.cols(), o.bins());
  h << 0.5 * DirectHistograms(p, o, false), 0.5 * DirectHistograms(p, o, true);
  return h;
}

TEST(ShapeContext, BinningMatchesTheDirectDefinition) {
  using Angles = ShapeContextOptions::Angles;
  const Contour a = NoisyEllipse(90, 40, 70, 100, 120, 3, 5);
  for (int bins : {12, 10, 9}) {
    for (Angles angles : {Angles::kImage, Angles::kTangent, Angles::kBoth}) {
      for (int span : {1, 3}) {
        ShapeContextOptions o;
        o.angular_bins = bins;
        o.angles = angles;
        o.tangent_span = span;
        const Eigen::MatrixXd fast = ShapeContexts(a, o), direct = DirectHistograms(a, o);
        ASSERT_EQ(fast.cols(), o.bins());
        // Random points fall on a boundary only by rounding: no count moves.
        EXPECT_LT((fast - direct).cwiseAbs().maxCoeff(), 1e-12)
            << bins << " bins, angles " << static_cast<int>(angles) << ", span " << span;
      }
    }
  }
  // Points on a pixel lattice: offsets exactly along the axes and the
  // diagonals, where the bin edges 0, π/2, π, 3π/2 decide.
  Contour grid(2, 36);
  for (int i = 0; i < 36; ++i) grid.col(i) << 10.5 + (i % 6) * 4, 20.5 + (i / 6) * 4;
  ShapeContextOptions o;
  o.angles = Angles::kImage;
  EXPECT_LT((ShapeContexts(grid, o) - DirectHistograms(grid, o)).cwiseAbs().maxCoeff(), 1e-12);
}

// ShapeContextsAt from the contour's own points and tangents is
// ShapeContexts: the per-query path and the each-pair-once path agree, for
// 12 bins (comparisons) and 10 (polynomial atan2).
TEST(ShapeContext, QueriesAtTheContourPointsGiveItsOwnHistograms) {
  using Angles = ShapeContextOptions::Angles;
  const Contour a = NoisyEllipse(150, 60, 90, 200, 180, 2, 11);
  for (int bins : {12, 10}) {
    for (Angles angles : {Angles::kImage, Angles::kTangent, Angles::kBoth}) {
      ShapeContextOptions o;
      o.angular_bins = bins;
      o.angles = angles;
      const int n = static_cast<int>(a.cols());
      const Eigen::MatrixXd own = ShapeContexts(a, o),
                            at = ShapeContextsAt(a, ChordTangents(a, o.tangent_span), a, o);
      EXPECT_LT((own - at).cwiseAbs().maxCoeff(), 1e-12)
          << bins << " bins, angles " << static_cast<int>(angles);
      // Against std::atan2: exact with 12 bins (comparisons); the 1e-5 rad
      // polynomial atan2 of other counts may move a count at a bin edge.
      const double slack = bins == 12 ? 1e-12 : 1.0 / (n - 1) + 1e-12;
      EXPECT_LE((own - DirectHistograms(a, o)).cwiseAbs().maxCoeff(), slack)
          << bins << " bins, angles " << static_cast<int>(angles);
    }
  }
}

TEST(ShapeContext, PairCostsEqualTheCostMatrix) {
  std::mt19937 rng(4);
  const Eigen::MatrixXd a = RandomHistograms(6, 120, 0.5, rng);
  const Eigen::MatrixXd b = RandomHistograms(8, 120, 0.5, rng);
  const Eigen::MatrixXd cost = ChiSquaredCosts(a, b);
  const ChiSquaredPairs pairs(a, b);
  for (int i = 0; i < a.rows(); ++i) {
    for (int j = 0; j < b.rows(); ++j) EXPECT_NEAR(pairs(i, j), cost(i, j), 1e-6) << i << ", " << j;
  }
}

TEST(ShapeContext, DistinctPointsOfAShapeHaveDistinctDescriptors) {
  const Contour a = Ellipse(60, 20, 60, 0, 0);
  const Eigen::MatrixXd h = ShapeContexts(a);
  const Eigen::MatrixXd cost = ChiSquaredCosts(h, h);
  // The end of the long axis differs from the middle of the side.
  EXPECT_GT(cost(0, 15), 0.2);
}

TEST(ShapeContext, TangentRelativeAnglesAreRotationInvariant) {
  ShapeContextOptions o;
  o.angles = ShapeContextOptions::Angles::kTangent;
  const Contour a = Ellipse(72, 30, 50, 0, 0);
  Eigen::Matrix2d rot;
  rot << std::cos(0.7), -std::sin(0.7), std::sin(0.7), std::cos(0.7);
  const Contour b = rot * a;
  const Eigen::MatrixXd cost = ChiSquaredCosts(ShapeContexts(a, o), ShapeContexts(b, o));
  // Bin boundaries may split a few counts differently; the diagonal stays small.
  EXPECT_LT(cost.diagonal().mean(), 0.05);
}

}  // namespace
}  // namespace cmotion
