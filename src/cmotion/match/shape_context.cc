#include "cmotion/match/shape_context.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// atan2 in [-pi, pi] to within 1e-5 rad: a minimax polynomial for atan on
// [0, 1] and octant symmetry. Several times faster than std::atan2, and far
// finer than an angular bin (30 degrees by default).
double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (hi == 0) return 0.0;
  const double t = lo / hi, t2 = t * t;
  const double r0 =
      t * (0.99997726 +
           t2 * (-0.33262347 +
                 t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 - t2 * 0.01172120)))));
  double r = r0;
  if (ay > ax) r = std::numbers::pi / 2 - r;
  if (x < 0) r = std::numbers::pi - r;
  return y < 0 ? -r : r;
}

}  // namespace

void ShapeContextOptions::Check() const {
  CMOTION_CHECK(radial_bins >= 1 && radial_bins <= 64) << "ShapeContextOptions.radial_bins";
  CMOTION_CHECK(angular_bins >= 1 && angular_bins <= 360) << "ShapeContextOptions.angular_bins";
  CMOTION_CHECK(r_inner > 0 && r_outer > r_inner) << "ShapeContextOptions.r_inner/r_outer";
}

Eigen::MatrixXd ShapeContextsAt(const Points2& queries, const Points2& query_tangents,
                                const Contour& points, const ShapeContextOptions& options) {
  options.Check();
  const int n = static_cast<int>(points.cols()), q_count = static_cast<int>(queries.cols());
  CMOTION_CHECK_GE(n, 2);
  CMOTION_CHECK_EQ(query_tangents.cols(), queries.cols());
  const int nr = options.radial_bins, na = options.angular_bins;
  // Mean pairwise distance of the contour: the scale unit.
  double total = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) total += (points.col(i) - points.col(j)).norm();
  }
  const double mean = total / (0.5 * n * (n - 1));
  CMOTION_CHECK_GT(mean, 0) << "all points coincide";
  // Squared radial edges in absolute units: edge_k = mean * r_inner * ratio^k.
  std::vector<double> edge2(nr + 1);
  const double log_in = std::log(options.r_inner), log_out = std::log(options.r_outer);
  for (int k = 0; k <= nr; ++k) {
    const double e = mean * std::exp(log_in + (log_out - log_in) * k / nr);
    edge2[k] = e * e;
  }
  const double two_pi = 2 * std::numbers::pi;
  Eigen::MatrixXd hist = Eigen::MatrixXd::Zero(q_count, nr * na);
  for (int i = 0; i < q_count; ++i) {
    const double ref =
        options.tangent_relative ? std::atan2(query_tangents(1, i), query_tangents(0, i)) : 0.0;
    int counted = 0;
    for (int j = 0; j < n; ++j) {
      const double dx = points(0, j) - queries(0, i), dy = points(1, j) - queries(1, i);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= edge2[nr] || r2 < 1e-18) continue;
      // Radial bin: first k with r2 < edge2[k + 1] (bin 0 also takes r < edge_0).
      int rb = 0;
      while (rb < nr - 1 && r2 >= edge2[rb + 1]) ++rb;
      double theta = FastAtan2(dy, dx) - ref;
      theta -= two_pi * std::floor(theta / two_pi);
      int ab = static_cast<int>(theta / two_pi * na);
      if (ab >= na) ab = na - 1;
      hist(i, rb * na + ab) += 1;
      ++counted;
    }
    if (counted > 0) hist.row(i) /= counted;
  }
  return hist;
}

Eigen::MatrixXd ShapeContexts(const Contour& points, const ShapeContextOptions& options) {
  const int n = static_cast<int>(points.cols());
  Points2 tangents(2, n);
  for (int i = 0; i < n; ++i)
    tangents.col(i) = points.col((i + 1) % n) - points.col((i + n - 1) % n);
  return ShapeContextsAt(points, tangents, points, options);
}

Eigen::MatrixXd ChiSquaredCosts(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  CMOTION_CHECK_EQ(a.cols(), b.cols());
  const Eigen::Index na = a.rows(), nb = b.rows(), k = a.cols();
  // Row-major single-precision copies: each histogram contiguous, four bins
  // per SIMD lane group. Bin values are counts / total in [0, 1], where
  // float's 24-bit mantissa keeps the cost to ~1e-7.
  using RowMajorF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajorF af = a.cast<float>(), bf = b.cast<float>();
  const Eigen::VectorXd sa = a.rowwise().sum(), sb = b.rowwise().sum();
  Eigen::MatrixXd cost(na, nb);
  // (x - y)² / (x + y) = (x + y) - 4xy / (x + y), so
  // cost = 1/2 (Σx + Σy) - 2 Σ xy / (x + y); bins where x + y = 0 add 0
  // (the tiny guard turns 0/0 into 0).
  constexpr float kTiny = 1e-30f;
  for (Eigen::Index i = 0; i < na; ++i) {
    const auto x = Eigen::Map<const Eigen::ArrayXf>(af.data() + i * k, k);
    for (Eigen::Index j = 0; j < nb; ++j) {
      const auto y = Eigen::Map<const Eigen::ArrayXf>(bf.data() + j * k, k);
      const float cross = (x * y / (x + y + kTiny)).sum();
      cost(i, j) = 0.5 * (sa(i) + sb(j)) - 2.0 * static_cast<double>(cross);
    }
  }
  return cost;
}

}  // namespace cmotion
