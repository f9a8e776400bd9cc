#include "cmotion/match/tps.h"

#include <cmath>

#include <Eigen/LU>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

double Kernel(double r2) { return r2 > 1e-300 ? r2 * std::log(r2) : 0.0; }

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
  centers_ = (source.colwise() - center_) / scale_;
  const Points2 t = (target.colwise() - center_) / scale_;

  kernel_.resize(n, n);
  for (int i = 0; i < n; ++i) {
    kernel_(i, i) = 0;
    for (int j = i + 1; j < n; ++j) {
      kernel_(i, j) = kernel_(j, i) = Kernel((centers_.col(i) - centers_.col(j)).squaredNorm());
    }
  }
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 3, n + 3);
  system.topLeftCorner(n, n) = kernel_;
  system.topLeftCorner(n, n).diagonal().array() += lambda;
  for (int i = 0; i < n; ++i) {
    system(i, n) = system(n, i) = 1;
    system(i, n + 1) = system(n + 1, i) = centers_(0, i);
    system(i, n + 2) = system(n + 2, i) = centers_(1, i);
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
  const Eigen::Vector2d q = (p - center_) / scale_;
  Eigen::RowVector2d out = affine_.row(0) + q.x() * affine_.row(1) + q.y() * affine_.row(2);
  for (Eigen::Index i = 0; i < centers_.cols(); ++i) {
    out += Kernel((q - centers_.col(i)).squaredNorm()) * w_.row(i);
  }
  return center_ + scale_ * out.transpose();
}

Points2 ThinPlateSpline::Apply(const Points2& points) const {
  Points2 out(2, points.cols());
  for (Eigen::Index k = 0; k < points.cols(); ++k)
    out.col(k) = Apply(Eigen::Vector2d(points.col(k)));
  return out;
}

double ThinPlateSpline::BendingEnergy() const { return (w_.transpose() * kernel_ * w_).trace(); }

}  // namespace cmotion
