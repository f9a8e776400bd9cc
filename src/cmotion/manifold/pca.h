// Principal component analysis: step 1 of the contour-manifold construction
// (paper §II.A.2), which projects the data onto the components with non-zero
// eigenvalue.
#pragma once

#include <Eigen/Core>

namespace cmotion {

struct Pca {
  Eigen::VectorXd mean;        // d
  Eigen::MatrixXd components;  // d by r, orthonormal columns, by decreasing variance
  Eigen::VectorXd variances;   // r eigenvalues of the covariance, decreasing
};

/// PCA of the columns of `x` (d by N samples). Components whose eigenvalue
/// is at most `relative_tolerance` times the largest are dropped (the
/// paper's "components with a zero eigenvalue").
Pca FitPca(const Eigen::MatrixXd& x, double relative_tolerance = 1e-10);

}  // namespace cmotion
