#include "cmotion/manifold/isomap_lle.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/QR>

namespace cmotion {
namespace {

// A Swiss roll: arc-length coordinate s along the spiral, height h.
struct Roll {
  Eigen::MatrixXd x;  // 3 by N
  Eigen::VectorXd s, h;
};

Roll SwissRoll(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ut(1.5 * M_PI, 4.5 * M_PI), uh(0, 30);
  Roll r{Eigen::MatrixXd(3, n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const double t = ut(rng), h = uh(rng);
    r.x.col(i) << t * std::cos(t), h, t * std::sin(t);
    // Arc length of the spiral r = t from 0 to t.
    r.s(i) = 0.5 * (t * std::sqrt(1 + t * t) + std::asinh(t));
    r.h(i) = h;
  }
  return r;
}

double AbsCorrelation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::VectorXd ac = a.array() - a.mean(), bc = b.array() - b.mean();
  return std::abs(ac.dot(bc) / (ac.norm() * bc.norm()));
}

// Correlation of `target` with its best linear prediction from the rows of
// y (the embedding is determined up to a rotation, scale and sign).
double LinearFitCorrelation(const Eigen::MatrixXd& y, const Eigen::VectorXd& target) {
  Eigen::MatrixXd design(y.cols(), y.rows() + 1);
  design << y.transpose(), Eigen::VectorXd::Ones(y.cols());
  const Eigen::VectorXd coef = design.colPivHouseholderQr().solve(target);
  return AbsCorrelation(design * coef, target);
}

TEST(Isomap, RecoversTheSwissRollsCoordinates) {
  const Roll roll = SwissRoll(1000, 5);
  const Eigen::MatrixXd y = IsomapEmbedding(roll.x, Symmetrize(NearestNeighbours(roll.x, 8)), 2);
  // The roll is three times longer than high: the first axis is the arc.
  EXPECT_GE(AbsCorrelation(y.row(0).transpose(), roll.s), 0.99);
  EXPECT_GE(LinearFitCorrelation(y, roll.s), 0.99);
  EXPECT_GE(LinearFitCorrelation(y, roll.h), 0.99);
}

TEST(Lle, RecoversTheSwissRollsArcLength) {
  const Roll roll = SwissRoll(1200, 6);
  // 10 neighbours: with 12 the arc came out at 0.977, with 15 at 0.86 (the
  // neighbourhoods start to reach across the roll's turns).
  const Eigen::MatrixXd y = LleEmbedding(roll.x, NearestNeighbours(roll.x, 10), 2);
  EXPECT_GE(AbsCorrelation(y.row(0).transpose(), roll.s), 0.99);
  EXPECT_GE(LinearFitCorrelation(y, roll.s), 0.99);
  // LLE does not preserve distances: the height comes out bent (0.82–0.97
  // over five rolls), but it is there.
  EXPECT_GE(LinearFitCorrelation(y, roll.h), 0.8);
}

TEST(Isomap, DisconnectedGraphIsRefused) {
  Eigen::MatrixXd x(1, 4);
  x << 0, 1, 10, 11;
  const Neighbourhoods nb = {{1}, {0}, {3}, {2}};
  EXPECT_ANY_THROW(IsomapEmbedding(x, nb, 1));
}

}  // namespace
}  // namespace cmotion
