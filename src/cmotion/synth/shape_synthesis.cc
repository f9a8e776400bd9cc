#include "cmotion/synth/shape_synthesis.h"

#include <algorithm>
#include <cmath>

#include "cmotion/core/check.h"

namespace cmotion {
void ShapeSynthesisOptions::Check() const {
  CMOTION_CHECK_GE(window, 1) << "ShapeSynthesisOptions.window";
  CMOTION_CHECK(anchor_weight > 0) << "ShapeSynthesisOptions.anchor_weight";
}

ShapeSynthesizer::ShapeSynthesizer(const Contour& photo, const Eigen::VectorXd& partner_index,
                                   int n_ref, double height_ratio,
                                   const ShapeSynthesisOptions& options)
    : photo_(photo),
      partner_(partner_index),
      n_ref_(n_ref),
      ratio_(height_ratio),
      options_(options) {
  options_.Check();
  const int n = static_cast<int>(photo_.cols());
  CMOTION_CHECK_GE(n, 3);
  CMOTION_CHECK_EQ(partner_.size(), n);
  CMOTION_CHECK_GE(n_ref_, 3);
  if (options_.method != Synthesis::kSegments) return;
  // Normal equations of Σ_i |q_{i+1} − q_i − g_i|² + λ Σ_i |q_i − d_i|²:
  // (DᵀD + λ I) q = Dᵀ g + λ d, the same for x and y and for every frame.
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + options_.anchor_weight);
    t.emplace_back(i, CyclicIndex(i + 1, n), -1.0);
    t.emplace_back(i, CyclicIndex(i - 1, n), -1.0);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  solver_.compute(a);
  CMOTION_CHECK(solver_.info() == Eigen::Success) << "shape synthesis system";
}

Eigen::Vector2d ShapeSynthesizer::Partner(const Points2& ref, int i) const {
  const double f = partner_(i) - std::floor(partner_(i));
  const int j = CyclicIndex(static_cast<int>(std::floor(partner_(i))), n_ref_);
  return (1 - f) * ref.col(j) + f * ref.col(CyclicIndex(j + 1, n_ref_));
}

Points2 ShapeSynthesizer::PartnerPoints(const Points2& ref) const {
  CMOTION_CHECK_EQ(ref.cols(), n_ref_);
  Points2 out(2, photo_.cols());
  for (Eigen::Index i = 0; i < photo_.cols(); ++i) out.col(i) = Partner(ref, static_cast<int>(i));
  return out;
}

Points2 ShapeSynthesizer::Synthesize(const Points2& ref0, const Points2& ref_t) const {
  CMOTION_CHECK_EQ(ref0.cols(), n_ref_);
  CMOTION_CHECK_EQ(ref_t.cols(), n_ref_);
  const int n = static_cast<int>(photo_.cols());
  // Displacement targets d_i.
  Points2 target(2, n);
  for (int i = 0; i < n; ++i) {
    target.col(i) = photo_.col(i) + ratio_ * (Partner(ref_t, i) - Partner(ref0, i));
  }
  if (options_.method == Synthesis::kDisplacement) return target;

  // The similarity of each photo segment (i, i+1): fitted to the reference
  // points within `window` samples of the segment's partner (the midpoint
  // of its two ends' partners), frame 0 to t.
  const int w = options_.window;
  Points2 g(2, n);
  for (int i = 0; i < n; ++i) {
    const int i1 = CyclicIndex(i + 1, n);
    double p0 = partner_(i), p1 = partner_(i1);
    if (p1 < p0 - 0.5 * n_ref_) p1 += n_ref_;
    if (p1 > p0 + 0.5 * n_ref_) p1 -= n_ref_;
    const int centre = static_cast<int>(std::lround(0.5 * (p0 + p1)));
    Eigen::Vector2d m0 = Eigen::Vector2d::Zero(), mt = Eigen::Vector2d::Zero();
    for (int k = -w; k <= w; ++k) {
      const int j = CyclicIndex(centre + k, n_ref_);
      m0 += ref0.col(j);
      mt += ref_t.col(j);
    }
    m0 /= 2 * w + 1;
    mt /= 2 * w + 1;
    double dot = 0, cross = 0, n0 = 0, nt = 0;
    for (int k = -w; k <= w; ++k) {
      const int j = CyclicIndex(centre + k, n_ref_);
      const Eigen::Vector2d u = ref0.col(j) - m0, v = ref_t.col(j) - mt;
      dot += u.dot(v);
      cross += u.x() * v.y() - u.y() * v.x();
      n0 += u.squaredNorm();
      nt += v.squaredNorm();
    }
    const double angle = std::atan2(cross, dot);
    const double s = options_.scale && n0 > 0 ? std::clamp(std::sqrt(nt / n0), 0.5, 2.0) : 1.0;
    const Eigen::Vector2d e = photo_.col(i1) - photo_.col(i);
    const double c = std::cos(angle), sn = std::sin(angle);
    g.col(i) = s * Eigen::Vector2d(c * e.x() - sn * e.y(), sn * e.x() + c * e.y());
  }
  // Right-hand side Dᵀ g + λ d, with (D q)_i = q_{i+1} − q_i.
  Eigen::MatrixXd rhs(n, 2);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d r =
        g.col(CyclicIndex(i - 1, n)) - g.col(i) + options_.anchor_weight * target.col(i);
    rhs.row(i) = r.transpose();
  }
  const Eigen::MatrixXd q = solver_.solve(rhs);
  return q.transpose();
}

}  // namespace cmotion
