#include "cmotion/match/assignment.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

// Minimum over all injections rows -> cols (rows <= cols), by enumeration.
double BruteForce(const Eigen::MatrixXd& c) {
  const int rows = static_cast<int>(c.rows()), cols = static_cast<int>(c.cols());
  std::vector<int> perm(cols);
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double s = 0;
    for (int i = 0; i < rows; ++i) s += c(i, perm[i]);
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// An independent O(n^3) Hungarian method with row/column potentials (the
// classic shortest-path formulation), square matrices only.
double Hungarian(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  double cost = 0;
  for (int j = 1; j <= n; ++j) cost += a(p[j] - 1, j - 1);
  return cost;
}

void ExpectValidPermutation(const AssignmentResult& r, int n) {
  std::vector<int> seen(n, 0);
  for (int j : r.row_to_col) {
    ASSERT_GE(j, 0);
    ASSERT_LT(j, n);
    ++seen[j];
  }
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(Assignment, MatchesBruteForceOnSmallSquareProblems) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 10);
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd c(n, n);
      for (int k = 0; k < c.size(); ++k) c.data()[k] = u(rng);
      const AssignmentResult r = SolveAssignment(c);
      ExpectValidPermutation(r, n);
      EXPECT_NEAR(r.cost, BruteForce(c), 1e-9) << "n=" << n << " trial " << trial;
    }
  }
}

TEST(Assignment, RectangularProblemsUseDummies) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 10);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd wide(4, 7);
    for (int k = 0; k < wide.size(); ++k) wide.data()[k] = u(rng);
    const AssignmentResult r = SolveAssignment(wide, 0.0);
    EXPECT_NEAR(r.cost, BruteForce(wide), 1e-9);
    EXPECT_EQ(std::count(r.row_to_col.begin(), r.row_to_col.end(), -1), 0);
    EXPECT_EQ(std::count(r.col_to_row.begin(), r.col_to_row.end(), -1), 3);
    const Eigen::MatrixXd tall = wide.transpose();
    const AssignmentResult rt = SolveAssignment(tall, 0.0);
    EXPECT_NEAR(rt.cost, r.cost, 1e-9);
    EXPECT_EQ(std::count(rt.row_to_col.begin(), rt.row_to_col.end(), -1), 3);
  }
}

TEST(Assignment, MatchesIndependentHungarianUpTo1000) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n : {10, 50, 200, 500, 1000}) {
    Eigen::MatrixXd c(n, n);
    for (int k = 0; k < c.size(); ++k) c.data()[k] = u(rng);
    const AssignmentResult r = SolveAssignment(c);
    ExpectValidPermutation(r, n);
    EXPECT_NEAR(r.cost, Hungarian(c), 1e-9 * n) << "n=" << n;
  }
}

// Many exact ties, and near-ties a rounding error apart: the inputs that make
// a naive augmenting row reduction cycle.
TEST(Assignment, TiesAndNearTiesTerminateOptimally) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> small(0, 3);
  std::uniform_real_distribution<double> tiny(0, 1e-15);
  for (int n : {8, 60, 300}) {
    Eigen::MatrixXd ties(n, n), near(n, n);
    for (int k = 0; k < ties.size(); ++k) {
      ties.data()[k] = small(rng);
      near.data()[k] = 1.0 + tiny(rng);
    }
    const AssignmentResult rt = SolveAssignment(ties);
    ExpectValidPermutation(rt, n);
    EXPECT_NEAR(rt.cost, Hungarian(ties), 1e-9);
    const AssignmentResult rn = SolveAssignment(near);
    ExpectValidPermutation(rn, n);
    EXPECT_NEAR(rn.cost, Hungarian(near), 1e-9);
    const AssignmentResult rc = SolveAssignment(Eigen::MatrixXd::Constant(n, n, 0.3));
    ExpectValidPermutation(rc, n);
    EXPECT_NEAR(rc.cost, 0.3 * n, 1e-9);
  }
}

TEST(Assignment, ShapeContextLikeCostsOfARotatedCycle) {
  // cost(i, j) = circular distance between i + 17 and j: the optimum is the
  // rotation, cost 0.
  const int n = 200;
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int d = std::abs((i + 17) % n - j);
      c(i, j) = std::min(d, n - d);
    }
  }
  const AssignmentResult r = SolveAssignment(c);
  for (int i = 0; i < n; ++i) EXPECT_EQ(r.row_to_col[i], (i + 17) % n);
  EXPECT_EQ(r.cost, 0);
}

}  // namespace
}  // namespace cmotion
