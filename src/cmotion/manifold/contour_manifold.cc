#include "cmotion/manifold/contour_manifold.h"

#include <algorithm>
#include <cmath>

#include "cmotion/core/check.h"

namespace cmotion {
void ContourManifoldOptions::Check() const {
  CMOTION_CHECK_GE(dims, 1) << "ContourManifoldOptions.dims";
  CMOTION_CHECK_GE(temporal_radius, 0) << "ContourManifoldOptions.temporal_radius";
  CMOTION_CHECK_GE(spatial_radius, 0) << "ContourManifoldOptions.spatial_radius";
  CMOTION_CHECK(time_scale > 0) << "ContourManifoldOptions.time_scale";
  CMOTION_CHECK(kappa >= 0) << "ContourManifoldOptions.kappa";
  CMOTION_CHECK(pca_tolerance >= 0 && pca_tolerance < 1) << "ContourManifoldOptions.pca_tolerance";
  CMOTION_CHECK_GE(robust_iterations, 0) << "ContourManifoldOptions.robust_iterations";
  CMOTION_CHECK(outlier_threshold > 0) << "ContourManifoldOptions.outlier_threshold";
  CMOTION_CHECK(outlier_floor >= 0) << "ContourManifoldOptions.outlier_floor";
}

Eigen::SparseMatrix<double> ContourGraph(int frames, int points) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(frames) * points * 4);
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < points; ++i) {
      const int node = f * points + i;
      t.emplace_back(node, f * points + CyclicIndex(i + 1, points), 1.0);
      t.emplace_back(node, f * points + CyclicIndex(i - 1, points), 1.0);
      if (f + 1 < frames) t.emplace_back(node, node + points, 1.0);
      if (f > 0) t.emplace_back(node, node - points, 1.0);
    }
  }
  Eigen::SparseMatrix<double> g(frames * points, frames * points);
  g.setFromTriplets(t.begin(), t.end(), [](double a, double) { return a; });
  return g;
}

Eigen::MatrixXd NodeFeatures(const std::vector<Points2>& traj,
                             const ContourManifoldOptions& options) {
  const int frames = static_cast<int>(traj.size());
  CMOTION_CHECK_GE(frames, 1);
  const int points = static_cast<int>(traj[0].cols());
  const int nodes = frames * points;
  if (options.feature == FeatureMap::kLiteral) {
    Eigen::MatrixXd f(3, nodes);
    for (int t = 0; t < frames; ++t) {
      for (int i = 0; i < points; ++i) {
        f.col(t * points + i) << traj[t](0, i), traj[t](1, i), options.time_scale * t;
      }
    }
    return f;
  }
  const int w = options.temporal_radius, s = options.spatial_radius;
  const int cells = (2 * w + 1) * (2 * s + 1);
  Eigen::MatrixXd f(2 * cells, nodes);
  for (int t = 0; t < frames; ++t) {
    for (int i = 0; i < points; ++i) {
      Eigen::VectorXd col(2 * cells);
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      int c = 0;
      for (int dt = -w; dt <= w; ++dt) {
        const int tt = std::clamp(t + dt, 0, frames - 1);
        for (int ds = -s; ds <= s; ++ds, ++c) {
          const Eigen::Vector2d p = traj[tt].col(CyclicIndex(i + ds, points));
          col.segment<2>(2 * c) = p;
          mean += p;
        }
      }
      mean /= cells;
      for (int q = 0; q < cells; ++q) col.segment<2>(2 * q) -= mean;
      f.col(t * points + i) = col;
    }
  }
  return f;
}

std::vector<Points2> ContourManifold::BackProject(const std::vector<Points2>& traj) const {
  // x ≈ mean + A diag(g) Aᵀ (x − mean), applied node by node (d by d).
  const Eigen::MatrixXd& a = olpp_.projection;
  const Eigen::MatrixXd op = a * gains_.asDiagonal() * a.transpose();
  const Eigen::VectorXd& mu = olpp_.mean;
  const Eigen::Index d = op.rows();
  Eigen::VectorXd feature(d), recon(d);
  std::vector<Points2> out(m_, Points2::Zero(2, n_));
  if (options_.feature == FeatureMap::kLiteral) {
    for (int t = 0; t < m_; ++t) {
      for (int i = 0; i < n_; ++i) {
        feature << traj[t](0, i), traj[t](1, i), options_.time_scale * t;
        recon.noalias() = op * (feature - mu);
        out[t].col(i) = recon.head<2>() + mu.head<2>();
      }
    }
    return out;
  }
  // Overlap-add: every window's estimate of each position it holds.
  const int w = options_.temporal_radius, s = options_.spatial_radius;
  const int cells = (2 * w + 1) * (2 * s + 1);
  std::vector<Eigen::VectorXd> weight(m_, Eigen::VectorXd::Zero(n_));
  for (int t = 0; t < m_; ++t) {
    for (int i = 0; i < n_; ++i) {
      // The window's mean comes back from the input positions.
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      int c = 0;
      for (int dt = -w; dt <= w; ++dt) {
        const int tt = std::clamp(t + dt, 0, m_ - 1);
        for (int ds = -s; ds <= s; ++ds, ++c) {
          feature.segment<2>(2 * c) = traj[tt].col(CyclicIndex(i + ds, n_));
          mean += feature.segment<2>(2 * c);
        }
      }
      mean /= cells;
      for (int q = 0; q < cells; ++q) feature.segment<2>(2 * q) -= mean + mu.segment<2>(2 * q);
      recon.noalias() = op * feature;
      c = 0;
      for (int dt = -w; dt <= w; ++dt) {
        const int tt = t + dt;
        for (int ds = -s; ds <= s; ++ds, ++c) {
          if (tt < 0 || tt >= m_) continue;  // clamped copies are not estimates
          const int ii = CyclicIndex(i + ds, n_);
          out[tt].col(ii) += recon.segment<2>(2 * c) + mu.segment<2>(2 * c) + mean;
          weight[tt](ii) += 1;
        }
      }
    }
  }
  for (int t = 0; t < m_; ++t) {
    for (int i = 0; i < n_; ++i) out[t].col(i) /= weight[t](i);
  }
  return out;
}

namespace {

// The frames' trajectories checked (at least two frames, one number of
// points, at least 3, finite); their counts in *m and *n.
void CheckTrajectories(const std::vector<Points2>& trajectories, int* m, int* n) {
  *m = static_cast<int>(trajectories.size());
  CMOTION_CHECK_GE(*m, 2) << "a contour manifold needs at least two frames";
  *n = static_cast<int>(trajectories[0].cols());
  CMOTION_CHECK_GE(*n, 3);
  for (const Points2& p : trajectories) {
    CMOTION_CHECK_EQ(p.cols(), *n) << "every frame needs the same number of points";
    CMOTION_CHECK(p.allFinite());
  }
}

// Eq. 5: the graph's edges weighted by the heat kernel of their nodes'
// features at scale kappa.
Eigen::SparseMatrix<double> HeatKernelWeights(const Eigen::SparseMatrix<double>& graph,
                                              const Eigen::MatrixXd& features, double kappa) {
  Eigen::SparseMatrix<double> weights = graph;
  for (int col = 0; col < weights.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(weights, col); it; ++it) {
      it.valueRef() =
          std::exp(-(features.col(it.row()) - features.col(it.col())).squaredNorm() / kappa);
    }
  }
  return weights;
}

// The noise floor: the median of the smaller half of the PCA variances (a
// white-noise component adds the same variance to every direction).
double NoiseFloor(const Eigen::VectorXd& pca_variances) {
  std::vector<double> variances(pca_variances.data(), pca_variances.data() + pca_variances.size());
  std::sort(variances.begin(), variances.end());
  const std::size_t half = std::max<std::size_t>(1, variances.size() / 2);
  return variances.size() >= 2 ? variances[half / 2] : 0.0;
}

}  // namespace

ContourManifold::ContourManifold(const std::vector<Points2>& trajectories,
                                 const ContourManifoldOptions& options)
    : options_(options) {
  options_.Check();
  CheckTrajectories(trajectories, &m_, &n_);
  const Eigen::MatrixXd features = NodeFeatures(trajectories, options_);
  // Steps 2-3: the graph and its heat-kernel weights (eq. 5).
  const Eigen::SparseMatrix<double> graph = ContourGraph(m_, n_);
  kappa_ = options_.kappa > 0 ? options_.kappa : HeatKernelScale(features, graph);
  const Eigen::SparseMatrix<double> weights = HeatKernelWeights(graph, features, kappa_);
  // Steps 1, 4, 5: PCA, the OLPP basis, the embedding.
  const bool shrunk = options_.feature == FeatureMap::kWindow &&
                      options_.back_projection == BackProjection::kShrunk;
  OlppOptions olpp_options;
  // Shrinkage weighs every coordinate of the PCA rank.
  olpp_options.dims = shrunk ? static_cast<int>(features.rows()) : options_.dims;
  // The literal map keeps the paper's rule (drop only zero eigenvalues), so
  // that k = 3 is the identity it is in the text.
  olpp_options.pca_tolerance =
      options_.feature == FeatureMap::kLiteral ? 1e-10 : options_.pca_tolerance;
  olpp_ = FitOlpp(features, weights, olpp_options);
  const Eigen::MatrixXd coords = olpp_.projection.transpose() * (features.colwise() - olpp_.mean);
  const int k = std::min<int>(options_.dims, static_cast<int>(coords.rows()));
  embedding_ = coords.topRows(k);
  gains_ = Eigen::VectorXd::Ones(coords.rows());
  outliers_.assign(m_, std::vector<bool>(n_, false));
  if (!shrunk) {
    back_projected_ = BackProject(trajectories);
    return;
  }
  SetGains(coords);
  ReprojectRobustly(trajectories);
}

void ContourManifold::SetGains(const Eigen::MatrixXd& coords) {
  noise_floor_ = NoiseFloor(olpp_.pca_variances);
  for (Eigen::Index c = 0; c < coords.rows(); ++c) {
    const double var = coords.row(c).squaredNorm() / static_cast<double>(coords.cols());
    gains_(c) = var > 0 ? std::max(0.0, 1.0 - noise_floor_ / var) : 0.0;
  }
}

void ContourManifold::ReprojectRobustly(const std::vector<Points2>& trajectories) {
  // Gross outliers (a limb bridged to the body for a frame, a blob): beyond
  // outlier_threshold robust deviations (1.4826 × the median distance) of
  // the back-projection, and outlier_floor.
  std::vector<Points2> observed = trajectories;
  back_projected_ = BackProject(observed);
  std::vector<double> distance(static_cast<std::size_t>(m_) * n_), sorted;
  for (int round = 0; round < options_.robust_iterations; ++round) {
    for (int t = 0; t < m_; ++t) {
      for (int i = 0; i < n_; ++i) {
        distance[t * n_ + i] = (trajectories[t].col(i) - back_projected_[t].col(i)).norm();
      }
    }
    sorted = distance;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = std::max(options_.outlier_floor,
                                  options_.outlier_threshold * 1.4826 * sorted[sorted.size() / 2]);
    outlier_count_ = 0;
    bool any = false;  // outliers now or in the previous round: imputations to redo
    for (int t = 0; t < m_; ++t) {
      for (int i = 0; i < n_; ++i) {
        const bool out = distance[t * n_ + i] > limit;
        any = any || out || outliers_[t][i];
        outliers_[t][i] = out;
        outlier_count_ += out;
        observed[t].col(i) = out ? Eigen::Vector2d(back_projected_[t].col(i))
                                 : Eigen::Vector2d(trajectories[t].col(i));
      }
    }
    if (!any) break;
    back_projected_ = BackProject(observed);
  }
}

Points2 ContourManifold::PostureAt(double t) const {
  CMOTION_CHECK(std::isfinite(t));
  const auto& b = back_projected_;
  if (t <= 0) return b[0] + t * (b[1] - b[0]);
  if (t >= m_ - 1) return b[m_ - 1] + (t - (m_ - 1)) * (b[m_ - 1] - b[m_ - 2]);
  const int lo = static_cast<int>(std::floor(t));
  const double f = t - lo;
  return (1 - f) * b[lo] + f * b[std::min(lo + 1, m_ - 1)];
}

std::vector<Points2> ContourManifold::Resample(double t0, double t1, int count) const {
  CMOTION_CHECK_GE(count, 1);
  std::vector<Points2> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(PostureAt(count == 1 ? t0 : t0 + (t1 - t0) * k / (count - 1)));
  }
  return out;
}

}  // namespace cmotion
