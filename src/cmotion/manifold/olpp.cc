#include "cmotion/manifold/olpp.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cmotion/core/check.h"
#include "cmotion/manifold/pca.h"

namespace cmotion {
namespace {

// The eigenvector of the (generally non-symmetric) matrix m with the
// smallest real eigenvalue among those orthogonal to the columns of
// `previous`. M(k) has k - 1 spurious zero eigenvalues (its deflation
// projector's null space), whose eigenvectors are not orthogonal to the
// previous basis vectors; they are skipped. Returns the normalized vector.
Eigen::VectorXd SmallestValidEigenvector(const Eigen::MatrixXd& m, const Eigen::MatrixXd& previous,
                                         double* value) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(m);
  CMOTION_CHECK(eig.info() == Eigen::Success) << "OLPP eigen decomposition failed";
  std::vector<Eigen::Index> order(m.rows());
  for (Eigen::Index k = 0; k < m.rows(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](Eigen::Index p, Eigen::Index q) {
    return eig.eigenvalues()(p).real() < eig.eigenvalues()(q).real();
  });
  for (Eigen::Index k : order) {
    Eigen::VectorXd v = eig.eigenvectors().col(k).real();
    const double norm = v.norm();
    if (norm <= 0) continue;
    v /= norm;
    if (previous.cols() > 0 && (previous.transpose() * v).cwiseAbs().maxCoeff() > 1e-6) continue;
    *value = eig.eigenvalues()(k).real();
    return v;
  }
  CMOTION_CHECK(false) << "OLPP found no eigenvector orthogonal to the previous basis";
  return {};
}

}  // namespace

void OlppOptions::Check() const {
  CMOTION_CHECK_GE(dims, 1) << "OlppOptions.dims";
  CMOTION_CHECK(pca_tolerance >= 0) << "OlppOptions.pca_tolerance";
}

double HeatKernelScale(const Eigen::MatrixXd& x, const Eigen::SparseMatrix<double>& adjacency) {
  double sum = 0;
  long count = 0;
  for (int col = 0; col < adjacency.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, col); it; ++it) {
      if (it.row() == it.col()) continue;
      sum += (x.col(it.row()) - x.col(it.col())).squaredNorm();
      ++count;
    }
  }
  return count > 0 && sum > 0 ? sum / count : 1.0;
}

Olpp FitOlpp(const Eigen::MatrixXd& x, const Eigen::SparseMatrix<double>& w,
             const OlppOptions& options) {
  options.Check();
  const Eigen::Index n = x.cols();
  CMOTION_CHECK_EQ(w.rows(), n);
  CMOTION_CHECK_EQ(w.cols(), n);
  Olpp out;
  // Step 1: PCA.
  const Pca pca = FitPca(x, options.pca_tolerance);
  CMOTION_CHECK_GE(pca.components.cols(), 1) << "data has no variance";
  out.mean = pca.mean;
  out.pca_components = pca.components;
  out.pca_variances = pca.variances;
  const Eigen::MatrixXd y = pca.components.transpose() * (x.colwise() - pca.mean);  // r by N
  const Eigen::Index r = y.rows();
  // Steps 3-4: D and L = D - W, then Y D Yᵀ and Y L Yᵀ.
  const Eigen::VectorXd degree = Eigen::RowVectorXd::Ones(n) * w;  // column sums
  const Eigen::MatrixXd yd = y * degree.asDiagonal();
  const Eigen::MatrixXd s_d = yd * y.transpose();
  const Eigen::MatrixXd yw = (w * y.transpose()).transpose();  // Y W (W symmetric)
  const Eigen::MatrixXd s_l = s_d - yw * y.transpose();
  const Eigen::PartialPivLU<Eigen::MatrixXd> s_d_lu(s_d);
  const Eigen::MatrixXd s_d_inv = s_d_lu.inverse();
  CMOTION_CHECK(s_d_inv.allFinite()) << "Y D Yᵀ is singular";
  const Eigen::MatrixXd base = s_d_inv * s_l;
  const int k = std::min<int>(options.dims, static_cast<int>(r));
  out.basis_pca.resize(r, k);
  out.objective.resize(k);
  for (int j = 0; j < k; ++j) {
    Eigen::MatrixXd m = base;
    if (j > 0) {
      const Eigen::MatrixXd a = out.basis_pca.leftCols(j);
      const Eigen::MatrixXd b = a.transpose() * s_d_inv * a;
      m = (Eigen::MatrixXd::Identity(r, r) - s_d_inv * a * b.inverse() * a.transpose()) * base;
    }
    double value = 0;
    Eigen::VectorXd v = SmallestValidEigenvector(m, out.basis_pca.leftCols(j), &value);
    // Already orthogonal to the previous vectors in exact arithmetic; remove
    // the rounding so that AᵀA = I to machine precision.
    for (int q = 0; q < j; ++q) {
      const double dot = out.basis_pca.col(q).dot(v);
      out.orthogonality_defect = std::max(out.orthogonality_defect, std::abs(dot));
      v -= dot * out.basis_pca.col(q);
    }
    v.normalize();
    // Sign convention: the largest-magnitude entry is positive.
    Eigen::Index arg = 0;
    v.cwiseAbs().maxCoeff(&arg);
    if (v(arg) < 0) v = -v;
    out.basis_pca.col(j) = v;
    out.objective(j) = v.dot(s_l * v) / v.dot(s_d * v);
  }
  out.projection = pca.components * out.basis_pca;
  return out;
}

}  // namespace cmotion
