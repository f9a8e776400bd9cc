#include "cmotion/manifold/contour_manifold.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

// A breathing, translating ellipse: smooth trajectories with a known form.
std::vector<Points2> Ellipse(int frames, int n, double noise = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, noise > 0 ? noise : 1);
  std::vector<Points2> out;
  for (int t = 0; t < frames; ++t) {
    Points2 p(2, n);
    const double rx = 40 + 8 * std::sin(0.3 * t), ry = 70 - 5 * std::cos(0.2 * t);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      p.col(i) << 150 + 2.0 * t + rx * std::cos(a), 120 + ry * std::sin(a);
      if (noise > 0) p.col(i) += Eigen::Vector2d(noise * g(rng), noise * g(rng));
    }
    out.push_back(p);
  }
  return out;
}

double Rms(const std::vector<Points2>& a, const std::vector<Points2>& b) {
  double s = 0;
  long c = 0;
  for (std::size_t t = 0; t < a.size(); ++t) {
    s += (a[t] - b[t]).colwise().squaredNorm().sum();
    c += a[t].cols();
  }
  return std::sqrt(s / c);
}

TEST(ContourGraph, HasSpatialAndTemporalNeighbours) {
  const Eigen::SparseMatrix<double> g = ContourGraph(3, 5);
  EXPECT_EQ(g.nonZeros(), 3 * 5 * 2 + 2 * 2 * 5);
  EXPECT_EQ(g.coeff(0, 4), 1.0);   // cyclic spatial
  EXPECT_EQ(g.coeff(0, 5), 1.0);   // temporal
  EXPECT_EQ(g.coeff(0, 10), 0.0);  // two frames apart
}

TEST(ContourManifold, LiteralMapIsTheIdentityAtKThreeAndLosesShapeBelow) {
  const auto traj = Ellipse(10, 40);
  ContourManifoldOptions o;
  o.feature = FeatureMap::kLiteral;
  o.dims = 3;
  EXPECT_LT(Rms(ContourManifold(traj, o).back_projected(), traj), 1e-9);
  // k = 2 projects out the direction of least spread in (x, y, t), here t.
  o.dims = 2;
  EXPECT_GT(Rms(ContourManifold(traj, o).back_projected(), traj), 0.01);
}

TEST(ContourManifold, WindowMapReproducesSmoothMotionAndRemovesNoise) {
  const auto clean = Ellipse(30, 60);
  const ContourManifold m(clean, {});
  EXPECT_LT(Rms(m.back_projected(), clean), 0.05);
  EXPECT_EQ(m.outlier_count(), 0);
  EXPECT_LE(m.embedding().rows(), 6);  // k, or the PCA rank when smaller
  EXPECT_EQ(m.embedding().cols(), 30 * 60);
  const auto noisy = Ellipse(30, 60, 1.0, 7);
  const double before = Rms(noisy, clean);
  const ContourManifold denoised(noisy, {});
  const double after = Rms(denoised.back_projected(), clean);
  // White noise of σ = 1 px per coordinate: a window of 7 frames minus its
  // mean has variance σ² (1 − 1/7) in every direction, the floor the
  // smaller PCA eigenvalues estimate.
  EXPECT_NEAR(denoised.noise_floor(), 6.0 / 7.0, 0.15);
  for (Eigen::Index c = 0; c < denoised.gains().size(); ++c) {
    EXPECT_GE(denoised.gains()(c), 0.0);
    EXPECT_LE(denoised.gains()(c), 1.0);
  }
  // The window is temporal, so noise is removed along each trajectory.
  EXPECT_LT(after, 0.7 * before) << "before " << before << " after " << after;
}

TEST(ContourManifold, TruncatedWindowMapIsARankKModel) {
  const auto clean = Ellipse(30, 60);
  ContourManifoldOptions o;
  o.back_projection = BackProjection::kTruncated;
  o.dims = 14;  // the full rank of a 7-frame window: the identity
  EXPECT_LT(Rms(ContourManifold(clean, o).back_projected(), clean), 1e-9);
  o.dims = 1;
  EXPECT_GT(Rms(ContourManifold(clean, o).back_projected(), clean), 0.1);
}

TEST(ContourManifold, RobustReprojectionReplacesGrossOutliers) {
  const auto clean = Ellipse(30, 60);
  // σ = 0.5 px of noise and 30 gross errors, each one point of one frame
  // thrown 12 px (a segmentation that bridged a gap for a frame). A blob over
  // many points of several frames is not caught: its windows carry enough
  // variance to become coordinates of the model (docs/paper-map.md).
  auto observed = Ellipse(30, 60, std::sqrt(0.5), 3);
  std::mt19937 rng(11);
  std::vector<std::pair<int, int>> hurt;
  while (hurt.size() < 30) {
    const int t = static_cast<int>(rng() % 30), i = static_cast<int>(rng() % 60);
    if (std::find(hurt.begin(), hurt.end(), std::make_pair(t, i)) != hurt.end()) continue;
    const double angle = 2 * M_PI * (rng() % 360) / 360.0;
    observed[t].col(i) += 12 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    hurt.emplace_back(t, i);
  }
  ContourManifoldOptions o;
  o.robust_iterations = 0;
  const double plain = Rms(ContourManifold(observed, o).back_projected(), clean);
  const ContourManifold robust(observed, {});
  int flagged = 0;
  for (auto [t, i] : hurt) flagged += robust.outliers()[t][i];
  EXPECT_GE(flagged, 27);  // of 30
  EXPECT_LT(robust.outlier_count(), 2 * static_cast<int>(hurt.size()));
  const double after = Rms(robust.back_projected(), clean);
  EXPECT_LT(after, 0.6 * plain) << "plain " << plain << " robust " << after;
}

TEST(ContourManifold, FractionalTimesResamplingAndExtrapolation) {
  const auto traj = Ellipse(12, 30);
  const ContourManifold m(traj, {});
  const auto& b = m.back_projected();
  EXPECT_LT((m.PostureAt(4.0) - b[4]).norm(), 1e-12);
  EXPECT_LT((m.PostureAt(4.25) - (0.75 * b[4] + 0.25 * b[5])).norm(), 1e-9);
  EXPECT_LT((m.PostureAt(12.0) - (2 * b[11] - b[10])).norm(), 1e-9);
  EXPECT_LT((m.PostureAt(-1.0) - (2 * b[0] - b[1])).norm(), 1e-9);
  const auto span = m.Resample(2, 6, 9);
  ASSERT_EQ(span.size(), 9u);
  EXPECT_LT((span[0] - b[2]).norm(), 1e-12);
  EXPECT_LT((span[8] - b[6]).norm(), 1e-12);
  EXPECT_LT((span[4] - b[4]).norm(), 1e-9);
}

}  // namespace
}  // namespace cmotion
