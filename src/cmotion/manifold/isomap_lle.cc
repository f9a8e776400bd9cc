#include "cmotion/manifold/isomap_lle.h"

#include <algorithm>
#include <limits>
#include <queue>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>

#include "cmotion/core/check.h"

namespace cmotion {

Neighbourhoods NearestNeighbours(const Eigen::MatrixXd& x, int k) {
  const int n = static_cast<int>(x.cols());
  CMOTION_CHECK(k >= 1 && k < n);
  Neighbourhoods out(n);
  std::vector<std::pair<double, int>> d(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) d[j] = {(x.col(i) - x.col(j)).squaredNorm(), j};
    std::partial_sort(d.begin(), d.begin() + k + 1, d.end());
    for (int q = 0, taken = 0; taken < k; ++q) {
      if (d[q].second == i) continue;
      out[i].push_back(d[q].second);
      ++taken;
    }
  }
  return out;
}

Neighbourhoods GraphNeighbourhoods(const Eigen::SparseMatrix<double>& graph) {
  Neighbourhoods neighbours(static_cast<std::size_t>(graph.cols()));
  for (int col = 0; col < graph.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(graph, col); it; ++it) {
      neighbours[static_cast<std::size_t>(it.col())].push_back(static_cast<int>(it.row()));
    }
  }
  return neighbours;
}

Neighbourhoods Symmetrize(const Neighbourhoods& neighbours) {
  Neighbourhoods out = neighbours;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    for (int j : neighbours[i]) out[j].push_back(static_cast<int>(i));
  }
  for (auto& list : out) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

Eigen::MatrixXd IsomapEmbedding(const Eigen::MatrixXd& x, const Neighbourhoods& neighbours,
                                int dims) {
  const int n = static_cast<int>(x.cols());
  CMOTION_CHECK_EQ(static_cast<int>(neighbours.size()), n);
  CMOTION_CHECK(dims >= 1 && dims < n);
  // Squared geodesic distances, by Dijkstra from every node.
  Eigen::MatrixXd g(n, n);
  std::vector<double> dist(n);
  using Item = std::pair<double, int>;
  for (int s = 0; s < n; ++s) {
    std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    dist[s] = 0;
    heap.emplace(0.0, s);
    while (!heap.empty()) {
      const auto [du, u] = heap.top();
      heap.pop();
      if (du > dist[u]) continue;
      for (int v : neighbours[u]) {
        const double dv = du + (x.col(u) - x.col(v)).norm();
        if (dv < dist[v]) {
          dist[v] = dv;
          heap.emplace(dv, v);
        }
      }
    }
    for (int v = 0; v < n; ++v) {
      CMOTION_CHECK(std::isfinite(dist[v])) << "Isomap: the neighbourhood graph is disconnected";
      g(s, v) = dist[v] * dist[v];
    }
  }
  // Classical MDS: B = -1/2 J G J, top eigenvectors scaled by sqrt(eigenvalue).
  const Eigen::VectorXd row_mean = g.rowwise().mean();
  const double total_mean = row_mean.mean();
  Eigen::MatrixXd b = -0.5 * ((g.colwise() - row_mean).rowwise() - row_mean.transpose());
  b.array() -= 0.5 * total_mean;
  b = 0.5 * (b + b.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b);
  CMOTION_CHECK(eig.info() == Eigen::Success);
  Eigen::MatrixXd y(dims, n);
  for (int k = 0; k < dims; ++k) {
    const double value = std::max(0.0, eig.eigenvalues()(n - 1 - k));
    y.row(k) = std::sqrt(value) * eig.eigenvectors().col(n - 1 - k).transpose();
  }
  return y;
}

Eigen::MatrixXd LleEmbedding(const Eigen::MatrixXd& x, const Neighbourhoods& neighbours, int dims,
                             double regularization) {
  const int n = static_cast<int>(x.cols());
  CMOTION_CHECK_EQ(static_cast<int>(neighbours.size()), n);
  CMOTION_CHECK(dims >= 1 && dims + 1 < n);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int i = 0; i < n; ++i) {
    const std::vector<int>& nb = neighbours[i];
    const int k = static_cast<int>(nb.size());
    CMOTION_CHECK_GE(k, 1) << "LLE: node " << i << " has no neighbour";
    Eigen::MatrixXd z(x.rows(), k);
    for (int q = 0; q < k; ++q) z.col(q) = x.col(nb[q]) - x.col(i);
    Eigen::MatrixXd c = z.transpose() * z;
    const double trace = c.trace();
    c.diagonal().array() += regularization * (trace > 0 ? trace : 1.0);
    Eigen::VectorXd w = c.ldlt().solve(Eigen::VectorXd::Ones(k));
    w /= w.sum();
    for (int q = 0; q < k; ++q) triplets.emplace_back(i, nb[q], w(q));
  }
  Eigen::SparseMatrix<double> w(n, n);
  w.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  const Eigen::SparseMatrix<double> im = identity - w;
  const Eigen::MatrixXd m = Eigen::MatrixXd(Eigen::SparseMatrix<double>(im.transpose() * im));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  CMOTION_CHECK(eig.info() == Eigen::Success);
  // Skip the bottom (constant) eigenvector.
  Eigen::MatrixXd y(dims, n);
  for (int k = 0; k < dims; ++k)
    y.row(k) = eig.eigenvectors().col(k + 1).transpose() * std::sqrt(n);
  return y;
}

}  // namespace cmotion
