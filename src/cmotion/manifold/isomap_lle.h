// The two baselines of the paper's Table I: Isomap (Tenenbaum et al. 2000)
// and LLE (Roweis & Saul 2000), on the same nodes and neighbourhoods as
// OLPP.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace cmotion {

/// Neighbour lists: neighbours[i] are the indices adjacent to node i.
using Neighbourhoods = std::vector<std::vector<int>>;

/// The k nearest neighbours of every column of `x` (d by N), brute force.
Neighbourhoods NearestNeighbours(const Eigen::MatrixXd& x, int k);

/// The neighbour lists of a graph's adjacency (its non-zero entries), e.g.
/// ContourGraph's: the same neighbourhoods as OLPP's for the baselines.
Neighbourhoods GraphNeighbourhoods(const Eigen::SparseMatrix<double>& graph);

/// Symmetrized: j in neighbours[i] implies i in neighbours[j].
Neighbourhoods Symmetrize(const Neighbourhoods& neighbours);

/// Isomap: graph geodesics over `neighbours` with Euclidean edge lengths
/// (Dijkstra from every node), then classical MDS. Returns dims by N.
/// Throws CheckError when the graph is disconnected.
Eigen::MatrixXd IsomapEmbedding(const Eigen::MatrixXd& x, const Neighbourhoods& neighbours,
                                int dims);

/// LLE: each point's reconstruction weights from its neighbours (local Gram
/// matrix regularized by `regularization` times its trace), then the bottom
/// eigenvectors of (I - W)ᵀ(I - W) after the constant one. dims by N.
Eigen::MatrixXd LleEmbedding(const Eigen::MatrixXd& x, const Neighbourhoods& neighbours, int dims,
                             double regularization = 1e-3);

}  // namespace cmotion
