#include "cmotion/manifold/olpp.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "cmotion/manifold/pca.h"

namespace cmotion {
namespace {

// A chain graph over N points with heat weights.
Eigen::SparseMatrix<double> ChainWeights(const Eigen::MatrixXd& x, double kappa) {
  const int n = static_cast<int>(x.cols());
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i + 1 < n; ++i) {
    const double w = std::exp(-(x.col(i) - x.col(i + 1)).squaredNorm() / kappa);
    t.emplace_back(i, i + 1, w);
    t.emplace_back(i + 1, i, w);
  }
  Eigen::SparseMatrix<double> w(n, n);
  w.setFromTriplets(t.begin(), t.end());
  return w;
}

TEST(Pca, DropsZeroVarianceDirections) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd x(4, 50);
  for (int i = 0; i < 50; ++i) {
    const double a = g(rng), b = g(rng);
    x.col(i) << a, b, a + b, 7.0;  // rank 2 after centring
  }
  const Pca pca = FitPca(x);
  EXPECT_EQ(pca.components.cols(), 2);
  EXPECT_LT((pca.components.transpose() * pca.components - Eigen::Matrix2d::Identity()).norm(),
            1e-12);
  EXPECT_NEAR(pca.mean(3), 7.0, 1e-12);
}

// The independent reference: a_k minimizes the Rayleigh quotient
// aᵀ S_L a / aᵀ S_D a over the orthogonal complement of a_1 … a_{k-1},
// solved as a symmetric-definite generalized eigenproblem in a basis of the
// complement.
TEST(Olpp, MatchesAnIndependentDenseSolution) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const int d = 6, n = 80;
    Eigen::MatrixXd x(d, n);
    for (int i = 0; i < n; ++i) {
      const double s = 0.1 * i;
      for (int r = 0; r < d; ++r) x(r, i) = std::sin(s * (r + 1) + trial) + 0.05 * g(rng);
    }
    const Eigen::SparseMatrix<double> w = ChainWeights(x, 1.0);
    OlppOptions options;
    options.dims = 4;
    const Olpp olpp = FitOlpp(x, w, options);
    ASSERT_EQ(olpp.projection.cols(), 4);
    EXPECT_LT((olpp.projection.transpose() * olpp.projection - Eigen::Matrix4d::Identity()).norm(),
              1e-9);
    EXPECT_LT(olpp.orthogonality_defect, 1e-8);

    const Eigen::MatrixXd y = olpp.pca_components.transpose() * (x.colwise() - olpp.mean);
    const Eigen::VectorXd degree = Eigen::RowVectorXd::Ones(n) * w;
    const Eigen::MatrixXd s_d = y * degree.asDiagonal() * y.transpose();
    const Eigen::MatrixXd s_l = s_d - y * Eigen::MatrixXd(w) * y.transpose();
    const int r = static_cast<int>(y.rows());
    Eigen::MatrixXd found(r, 0);
    for (int k = 0; k < 4; ++k) {
      Eigen::MatrixXd q;  // orthonormal basis of the complement of `found`
      if (k == 0) {
        q = Eigen::MatrixXd::Identity(r, r);
      } else {
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(found);
        q = (qr.householderQ() * Eigen::MatrixXd::Identity(r, r)).rightCols(r - k);
      }
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(q.transpose() * s_l * q,
                                                                          q.transpose() * s_d * q);
      Eigen::VectorXd a = q * ges.eigenvectors().col(0);
      a.normalize();
      const double reference = a.dot(s_l * a) / a.dot(s_d * a);
      EXPECT_NEAR(olpp.objective(k), reference, 1e-8 * (1 + std::abs(reference))) << "k=" << k;
      EXPECT_NEAR(std::abs(a.dot(olpp.basis_pca.col(k))), 1.0, 1e-6) << "k=" << k;
      found.conservativeResize(r, k + 1);
      found.col(k) = olpp.basis_pca.col(k);
    }
    for (int k = 1; k < 4; ++k) EXPECT_GE(olpp.objective(k), olpp.objective(k - 1) - 1e-9);
  }
}

TEST(Olpp, FullRankBackProjectionIsExact) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd x(3, 40);
  for (int k = 0; k < x.size(); ++k) x.data()[k] = g(rng);
  OlppOptions options;
  options.dims = 3;
  const Olpp olpp = FitOlpp(x, ChainWeights(x, HeatKernelScale(x, ChainWeights(x, 1.0))), options);
  const Eigen::MatrixXd back =
      (olpp.projection * (olpp.projection.transpose() * (x.colwise() - olpp.mean))).colwise() +
      olpp.mean;
  EXPECT_LT((back - x).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace cmotion
