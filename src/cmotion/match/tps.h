// Thin-plate spline interpolation and smoothing (Bookstein 1989; the
// transform F of the paper's eq. 4).
#pragma once

#include <Eigen/Core>

#include "cmotion/core/types.h"

namespace cmotion {

/// f(p) = a0 + A p + Σ_i w_i U(|p - c_i|), U(r) = r² log r², fitted in
/// centred and scaled coordinates (the source points' centroid and RMS
/// radius) so λ does not depend on the image size.
class ThinPlateSpline {
 public:
  /// Fits f(source_i) ≈ target_i (both 2 by n, n ≥ 3, not all collinear).
  /// `lambda` = 0 interpolates exactly; larger values smooth toward the best
  /// affine map, minimizing Σ |f(s_i) - t_i|² + λ · bending energy (in the
  /// normalized units).
  ThinPlateSpline(const Points2& source, const Points2& target, double lambda = 0.0);

  /// f at each column of `points` (2 by m).
  Points2 Apply(const Points2& points) const;
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const;

  /// Bending energy of the fitted spline (normalized units).
  double BendingEnergy() const;

 private:
  // f at p, U(|p − c_i|) written to `scratch` (one value per centre).
  Eigen::Vector2d Apply(const Eigen::Vector2d& p, double* scratch) const;

  Eigen::Vector2d center_;
  double scale_ = 1;                            // normalized = (p - center) / scale
  Eigen::VectorXd cx_, cy_;                     // normalized source points
  Eigen::Matrix<double, Eigen::Dynamic, 2> w_;  // n by 2 kernel weights (normalized target)
  Eigen::Matrix<double, 3, 2> affine_;          // [1 x y] -> normalized target
  Eigen::MatrixXd kernel_;                      // K of the fit, for the energy
};

}  // namespace cmotion
