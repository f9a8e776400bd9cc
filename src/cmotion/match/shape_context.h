// Shape context descriptors (Belongie, Malik & Puzicha 2002) and the χ²
// matching cost of the paper's eq. 2.
#pragma once

#include <Eigen/Core>

#include "cmotion/contour/contour.h"  // ChordTangents
#include "cmotion/core/types.h"

namespace cmotion {

struct ShapeContextOptions {
  int radial_bins = 5;
  int angular_bins = 12;
  /// Radial bin edges run log-uniformly from r_inner to r_outer, in units of
  /// the shape's mean pairwise point distance. Closer points fall in the
  /// first bin, farther ones are not counted.
  double r_inner = 0.125;
  double r_outer = 2.0;
  /// What angles are measured from: the image x axis, each point's contour
  /// tangent (invariant to a local rotation), or both, as one histogram of
  /// twice the bins, each half weighing 1/2 (so the χ² cost is the mean of
  /// the two costs). Both is the default: it measures best on the figure
  /// generator's truth (docs/paper-map.md).
  enum class Angles { kImage, kTangent, kBoth };
  Angles angles = Angles::kBoth;
  /// The tangent at point i is the chord from point i − span to i + span.
  int tangent_span = 3;
  void Check() const;
  int bins() const { return radial_bins * angular_bins * (angles == Angles::kBoth ? 2 : 1); }
};

/// One normalized log-polar histogram per point of the closed contour
/// `points` (2 by n): returns n by bins(), rows summing to 1. Bin index is
/// radial * angular_bins + angular; with Angles::kBoth the image-axis bins
/// come first, then the tangent-relative ones.
Eigen::MatrixXd ShapeContexts(const Contour& points, const ShapeContextOptions& options = {});

/// Histograms of the contour `points` seen from arbitrary `queries` (2 by q):
/// the same bins and scale unit as ShapeContexts(points), with the query's
/// tangent taken from `query_tangents` (2 by q) for tangent angles. A
/// point of `points` closer than 1e-9 to the query is not counted (itself).
Eigen::MatrixXd ShapeContextsAt(const Points2& queries, const Points2& query_tangents,
                                const Contour& points, const ShapeContextOptions& options = {});

/// Eq. 2: cost(i, j) = 1/2 Σ_k (a_ik - b_jk)² / (a_ik + b_jk), over bins where
/// the denominator is > 0. `a` is n_a by K, `b` n_b by K; returns n_a by n_b.
Eigen::MatrixXd ChiSquaredCosts(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// Eq. 2 one pair at a time, for callers that need few of the costs (a
/// single-precision sum like ChiSquaredCosts', in another order: equal to
/// it within float rounding, about 1e-7).
class ChiSquaredPairs {
 public:
  ChiSquaredPairs(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
  double operator()(int i, int j) const;

 private:
  using RowMajorF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  int stride_;
  RowMajorF a_, b_;
  Eigen::VectorXd sum_a_, sum_b_;
};

}  // namespace cmotion
