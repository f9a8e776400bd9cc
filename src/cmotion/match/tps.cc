#include "cmotion/match/tps.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "cmotion/core/check.h"
#include "cmotion/core/fast_log.h"

namespace cmotion {
namespace {

// out[j] = U(|q − c_j|²), U(r²) = r² log r² (0 at r = 0), for the `count`
// centres (cx, cy); cloned for AVX2 and picked at run time.
__attribute__((target_clones("avx2", "default"))) void KernelRow(const double* cx, const double* cy,
                                                                 int count, double qx, double qy,
                                                                 double* out) {
  for (int j = 0; j < count; ++j) {
    const double dx = qx - cx[j], dy = qy - cy[j];
    const double r2 = dx * dx + dy * dy;
    // Evaluated everywhere and then selected: a conditional call would
    // keep the loop from vectorizing.
    const double u = r2 * FastLog(std::max(r2, 1e-300));
    out[j] = r2 > 1e-300 ? u : 0.0;
  }
}

}  // namespace

ThinPlateSpline::ThinPlateSpline(const Points2& source, const Points2& target, double lambda) {
  const int n = static_cast<int>(source.cols());
  CMOTION_CHECK_EQ(source.cols(), target.cols());
  CMOTION_CHECK_GE(n, 3);
  CMOTION_CHECK(lambda >= 0) << "lambda = " << lambda;
  CMOTION_CHECK(source.allFinite() && target.allFinite());
  center_ = source.rowwise().mean();
  scale_ = std::sqrt((source.colwise() - center_).squaredNorm() / n);
  CMOTION_CHECK_GT(scale_, 0) << "source points coincide";
  const Points2 centers = (source.colwise() - center_) / scale_;
  cx_ = centers.row(0).transpose();
  cy_ = centers.row(1).transpose();
  const Points2 t = (target.colwise() - center_) / scale_;

  kernel_.resize(n, n);
  std::vector<double> row(n);
  for (int i = 0; i < n; ++i) {
    kernel_(i, i) = 0;
    const int rest = n - 1 - i;
    KernelRow(cx_.data() + i + 1, cy_.data() + i + 1, rest, cx_(i), cy_(i), row.data());
    for (int k = 0; k < rest; ++k) kernel_(i, i + 1 + k) = kernel_(i + 1 + k, i) = row[k];
  }
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 3, n + 3);
  system.topLeftCorner(n, n) = kernel_;
  system.topLeftCorner(n, n).diagonal().array() += lambda;
  for (int i = 0; i < n; ++i) {
    system(i, n) = system(n, i) = 1;
    system(i, n + 1) = system(n + 1, i) = cx_(i);
    system(i, n + 2) = system(n + 2, i) = cy_(i);
  }
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 3, 2);
  rhs.topRows(n) = t.transpose();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
  const Eigen::MatrixXd solution = lu.solve(rhs);
  CMOTION_CHECK(solution.allFinite()) << "degenerate TPS system (collinear points?)";
  CMOTION_CHECK((system * solution - rhs).norm() <= 1e-3 * (1 + rhs.norm()))
      << "degenerate TPS system (collinear or repeated points)";
  w_ = solution.topRows(n);
  affine_ = solution.bottomRows(3);
}

Eigen::Vector2d ThinPlateSpline::Apply(const Eigen::Vector2d& p) const {
  std::vector<double> u(cx_.size());
  return Apply(p, u.data());
}

Eigen::Vector2d ThinPlateSpline::Apply(const Eigen::Vector2d& p, double* scratch) const {
  const Eigen::Vector2d q = (p - center_) / scale_;
  const int n = static_cast<int>(cx_.size());
  KernelRow(cx_.data(), cy_.data(), n, q.x(), q.y(), scratch);
  const Eigen::Map<const Eigen::VectorXd> u(scratch, n);
  const Eigen::Vector2d out(
      affine_(0, 0) + q.x() * affine_(1, 0) + q.y() * affine_(2, 0) + u.dot(w_.col(0)),
      affine_(0, 1) + q.x() * affine_(1, 1) + q.y() * affine_(2, 1) + u.dot(w_.col(1)));
  return center_ + scale_ * out;
}

Points2 ThinPlateSpline::Apply(const Points2& points) const {
  Points2 out(2, points.cols());
  std::vector<double> u(cx_.size());
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    out.col(k) = Apply(Eigen::Vector2d(points.col(k)), u.data());
  }
  return out;
}

double ThinPlateSpline::BendingEnergy() const { return (w_.transpose() * kernel_ * w_).trace(); }

}  // namespace cmotion
