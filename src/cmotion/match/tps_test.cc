#include "cmotion/match/tps.h"

#include <random>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

Points2 RandomPoints(int n, std::mt19937& rng, double range = 100) {
  std::uniform_real_distribution<double> u(0, range);
  Points2 p(2, n);
  for (int k = 0; k < p.size(); ++k) p.data()[k] = u(rng);
  return p;
}

TEST(Tps, InterpolatesExactlyWithoutRegularization) {
  std::mt19937 rng(1);
  const Points2 src = RandomPoints(40, rng), dst = RandomPoints(40, rng);
  const ThinPlateSpline tps(src, dst, 0.0);
  EXPECT_LT((tps.Apply(src) - dst).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Tps, ReproducesAffineMapsExactly) {
  std::mt19937 rng(2);
  const Points2 src = RandomPoints(30, rng);
  Eigen::Matrix2d a;
  a << 1.2, -0.3, 0.4, 0.9;
  const Eigen::Vector2d b(-7, 13);
  const Points2 dst = (a * src).colwise() + b;
  for (double lambda : {0.0, 1.0, 100.0}) {
    const ThinPlateSpline tps(src, dst, lambda);
    const Points2 probe = RandomPoints(25, rng, 150);
    const Points2 expected = (a * probe).colwise() + b;
    EXPECT_LT((tps.Apply(probe) - expected).cwiseAbs().maxCoeff(), 1e-7) << lambda;
    EXPECT_NEAR(tps.BendingEnergy(), 0.0, 1e-9);
  }
}

TEST(Tps, RegularizationTradesFitForSmoothness) {
  std::mt19937 rng(3);
  const Points2 src = RandomPoints(50, rng);
  Points2 dst = src + 5 * Points2::Random(2, 50);
  const ThinPlateSpline exact(src, dst, 0.0), smooth(src, dst, 10.0);
  const double fit_exact = (exact.Apply(src) - dst).norm();
  const double fit_smooth = (smooth.Apply(src) - dst).norm();
  EXPECT_LT(fit_exact, 1e-6);
  EXPECT_GT(fit_smooth, fit_exact);
  EXPECT_LT(smooth.BendingEnergy(), exact.BendingEnergy());
}

}  // namespace
}  // namespace cmotion
