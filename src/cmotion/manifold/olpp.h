// Orthogonal Locality Preserving Projections (Cai, He, Han & Zhang, IEEE
// TIP 2006): the paper's steps 1–5 and eq. 6–9, in general (any feature
// dimension, any number of nodes, a sparse symmetric weight matrix).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace cmotion {

struct OlppOptions {
  /// Number of basis vectors k (clamped to the PCA rank).
  int dims = 2;
  /// PCA step: eigenvalues at most this times the largest count as zero.
  double pca_tolerance = 1e-10;
  void Check() const;
};

struct Olpp {
  Eigen::VectorXd mean;  // d: the data mean removed before projecting
  /// d by k transformation A = A_PCA A_OLPP of eq. 9 (orthonormal columns):
  /// embedding y = Aᵀ (x - mean), back-projection x ≈ mean + A y.
  Eigen::MatrixXd projection;
  /// Locality objective aᵀ Y L Yᵀ a / aᵀ Y D Yᵀ a of each basis vector, in
  /// the PCA coordinates Y (non-decreasing in theory).
  Eigen::VectorXd objective;
  /// r by k basis in PCA coordinates (A_OLPP).
  Eigen::MatrixXd basis_pca;
  Eigen::MatrixXd pca_components;  // d by r (A_PCA)
  Eigen::VectorXd pca_variances;   // r PCA eigenvalues, decreasing
  /// Largest |a_jᵀ a_q| (j ≠ q) of the eigenvectors as M(k) gave them,
  /// before the rounding is removed: ~1e-12 when eq. 6–8 hold.
  double orthogonality_defect = 0;
};

/// OLPP of the columns of `x` (d by N) with the graph weights `w` (N by N,
/// symmetric, non-negative). D is the diagonal of column sums, L = D - W.
/// a_1 is the eigenvector of (Y D Yᵀ)⁻¹ Y L Yᵀ with the smallest eigenvalue;
/// a_k the one of M(k) = {I - (YDYᵀ)⁻¹ A B⁻¹ Aᵀ} (YDYᵀ)⁻¹ YLYᵀ with
/// B = Aᵀ (YDYᵀ)⁻¹ A, A = [a_1 … a_{k-1}] (eq. 6–8; see docs/paper-map.md on
/// eq. 7's transpose).
Olpp FitOlpp(const Eigen::MatrixXd& x, const Eigen::SparseMatrix<double>& w,
             const OlppOptions& options = {});

/// The heat-kernel parameter κ of eq. 5 by the usual heuristic (Belkin &
/// Niyogi): the mean squared length of the graph's edges.
double HeatKernelScale(const Eigen::MatrixXd& x, const Eigen::SparseMatrix<double>& adjacency);

}  // namespace cmotion
