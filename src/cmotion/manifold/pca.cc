#include "cmotion/manifold/pca.h"

#include <Eigen/Eigenvalues>

#include "cmotion/core/check.h"

namespace cmotion {

Pca FitPca(const Eigen::MatrixXd& x, double relative_tolerance) {
  CMOTION_CHECK(x.cols() >= 1 && x.rows() >= 1);
  CMOTION_CHECK(relative_tolerance >= 0);
  Pca pca;
  pca.mean = x.rowwise().mean();
  const Eigen::MatrixXd centred = x.colwise() - pca.mean;
  const Eigen::MatrixXd covariance = centred * centred.transpose() / static_cast<double>(x.cols());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance);
  CMOTION_CHECK(eig.info() == Eigen::Success);
  const Eigen::Index d = x.rows();
  const double largest = std::max(0.0, eig.eigenvalues()(d - 1));
  int r = 0;
  for (Eigen::Index k = d - 1; k >= 0; --k) {
    if (largest > 0 && eig.eigenvalues()(k) > relative_tolerance * largest) ++r;
  }
  pca.components.resize(d, r);
  pca.variances.resize(r);
  for (int k = 0; k < r; ++k) {
    pca.components.col(k) = eig.eigenvectors().col(d - 1 - k);
    pca.variances(k) = eig.eigenvalues()(d - 1 - k);
  }
  return pca;
}

}  // namespace cmotion
