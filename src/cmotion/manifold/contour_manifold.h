// The contour manifold of a reference motion (paper §II.A.2): a graph over
// the m·n contour nodes with spatial (i±1, cyclic) and temporal (t±1) edges,
// heat-kernel weights (eq. 5), the OLPP embedding Y = AᵀP (eq. 9) and its
// back-projection, plus postures at fractional times, resampled spans and
// extrapolation past either end.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "cmotion/core/types.h"
#include "cmotion/manifold/olpp.h"

namespace cmotion {

/// What each node (t, i) contributes as its feature vector.
enum class FeatureMap {
  /// The paper's literal p̃ = (x, y, t·time_scale): P is 3 by mn and A is
  /// 3 by k, so k = 3 back-projects to the identity and k < 3 projects out
  /// a direction of (x, y, t) space. Kept for reproduction.
  kLiteral,
  /// The node's spatio-temporal trajectory window: the positions of points
  /// i-s … i+s at frames t-w … t+w (clamped at the ends), minus their mean.
  /// Back-projection is a rank-k model of local motion; each position is the
  /// average of its estimates from every window that holds it.
  kWindow,
};

/// How the embedding maps back to trajectories.
enum class BackProjection {
  /// The paper's: x ≈ mean + A Aᵀ (x − mean) with the first k OLPP vectors.
  kTruncated,
  /// Every OLPP coordinate of the PCA rank, each scaled by its gain
  /// g = max(0, 1 − σ²/var) (var: the coordinate's variance over the nodes;
  /// σ²: the noise floor, the median of the smaller half of the PCA
  /// eigenvalues), so that coordinates at the noise floor are dropped and
  /// the rank follows the data; then robust re-projection: observations
  /// farther than `outlier_threshold` robust deviations from their
  /// back-projection are replaced by it and the back-projection repeated
  /// (see docs/paper-map.md). The literal map always truncates.
  kShrunk,
};

struct ContourManifoldOptions {
  FeatureMap feature = FeatureMap::kWindow;
  BackProjection back_projection = BackProjection::kShrunk;
  int dims = 6;             // k, the embedding dimension (and the truncation)
  int temporal_radius = 3;  // w (window)
  int spatial_radius = 0;   // s (window)
  double time_scale = 1.0;  // literal: pixels per frame along t
  double kappa = 0;         // eq. 5; 0: mean squared edge length
  /// PCA step of the window map: components with variance at most this
  /// fraction of the largest are dropped before OLPP. The default drops only
  /// zero eigenvalues, as the paper says (the literal map always does); the
  /// truncated window map measured best with 1e-2 (docs/paper-map.md).
  double pca_tolerance = 1e-10;
  /// kShrunk: re-projection rounds, and the outlier test: a point whose
  /// observation is farther from its back-projection than
  /// max(outlier_floor, outlier_threshold × 1.4826 × median distance) pixels.
  int robust_iterations = 10;
  double outlier_threshold = 8.0;
  double outlier_floor = 1.0;
  void Check() const;
};

class ContourManifold {
 public:
  /// `trajectories[t]` is 2 by n: point i of frame t (m >= 2 frames, the
  /// same n >= 3 in each).
  ContourManifold(const std::vector<Points2>& trajectories,
                  const ContourManifoldOptions& options = {});

  int frames() const { return m_; }
  int points() const { return n_; }
  /// k by m·n embedding, column t·n + i (eq. 9).
  const Eigen::MatrixXd& embedding() const { return embedding_; }
  const Olpp& olpp() const { return olpp_; }
  double kappa() const { return kappa_; }
  /// The m back-projected postures (2 by n each).
  const std::vector<Points2>& back_projected() const { return back_projected_; }
  /// kShrunk: the gain of each OLPP coordinate and the noise floor σ²
  /// (squared feature units); kTruncated: ones and 0.
  const Eigen::VectorXd& gains() const { return gains_; }
  double noise_floor() const { return noise_floor_; }
  /// Observations the robust re-projection replaced ([t][i]), and how many.
  const std::vector<std::vector<bool>>& outliers() const { return outliers_; }
  int outlier_count() const { return outlier_count_; }

  /// The posture at fractional time `t`: linear between back-projected
  /// frames inside [0, m-1]; outside, extended along the motion of the last
  /// (first) two frames.
  Points2 PostureAt(double t) const;
  /// `count` postures evenly spaced from time t0 to t1 (inclusive).
  std::vector<Points2> Resample(double t0, double t1, int count) const;

 private:
  std::vector<Points2> BackProject(const std::vector<Points2>& traj) const;
  /// The noise-floor gains of the embedding's coordinates `coords`.
  void SetGains(const Eigen::MatrixXd& coords);
  /// Robust re-projection of `trajectories`: the basis stays; gross outliers
  /// are replaced by their back-projection, for options_.robust_iterations
  /// rounds or until they no longer change.
  void ReprojectRobustly(const std::vector<Points2>& trajectories);

  ContourManifoldOptions options_;
  int m_ = 0, n_ = 0;
  double kappa_ = 1;
  Olpp olpp_;
  Eigen::VectorXd gains_;
  double noise_floor_ = 0;
  Eigen::MatrixXd embedding_;
  std::vector<Points2> back_projected_;
  std::vector<std::vector<bool>> outliers_;
  int outlier_count_ = 0;
};

/// The feature vector of every node (column t·n + i) under options.feature.
Eigen::MatrixXd NodeFeatures(const std::vector<Points2>& trajectories,
                             const ContourManifoldOptions& options);

/// The graph of the construction's step 2: node t·n + i adjacent to its
/// spatial (cyclic) and temporal neighbours; entries are 1.
Eigen::SparseMatrix<double> ContourGraph(int frames, int points);

}  // namespace cmotion
