#include "cmotion/render/arap.h"

#include <map>
#include <utility>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// One edge with its neighbourhood: endpoints i, j and the opposite vertices
// of its one or two triangles.
struct Edge {
  int i, j;
  std::vector<int> neighbours;  // i, j, l[, r]
  // Step 1: 2 by 2|N| matrix H with H v' = (e' - T e) for the stacked
  // neighbourhood coordinates v'.
  Eigen::MatrixXd h;
  // Step 2: (G^T G)^-1 G^T, 4 by 2|N|: similarity (c, s, tx, ty) from v'.
  Eigen::MatrixXd similarity;
  Eigen::Vector2d rest;  // e = v_j - v_i at rest
};

}  // namespace

struct ArapDeformer::Impl {
  int vertex_count = 0;
  std::vector<Edge> edges;
  std::vector<double> weights;                               // ω times each handle's own weight
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> step1;  // 2V unknowns (x0 y0 x1 y1 ...)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> step2;  // V unknowns, x and y apart
};

namespace {
// Each edge of the mesh with its neighbourhood {i, j, l, r} (eq. 13's N), the
// similarity fit over it and the rows of eq. 12's step-1 residual.
std::vector<Edge> EdgesOf(const TriangleMesh& rest) {
  std::vector<Edge> edges;
  // Edges and their opposite vertices.
  std::map<std::pair<int, int>, std::vector<int>> opposite;
  for (Eigen::Index f = 0; f < rest.triangles.cols(); ++f) {
    for (int k = 0; k < 3; ++k) {
      int a = rest.triangles(k, f), b = rest.triangles((k + 1) % 3, f);
      const int c = rest.triangles((k + 2) % 3, f);
      if (a > b) std::swap(a, b);
      opposite[{a, b}].push_back(c);
    }
  }
  const Points2& v = rest.vertices;
  for (const auto& [key, opp] : opposite) {
    Edge e;
    e.i = key.first;
    e.j = key.second;
    e.neighbours = {e.i, e.j};
    for (int o : opp) e.neighbours.push_back(o);
    const int nn = static_cast<int>(e.neighbours.size());
    // G: rows (x_k, y_k, 1, 0) and (y_k, -x_k, 0, 1), so that
    // G (c, s, tx, ty) = stacked T v_k for T = [[c, s], [-s, c]] + t.
    Eigen::MatrixXd g(2 * nn, 4);
    for (int q = 0; q < nn; ++q) {
      const Eigen::Vector2d p = v.col(e.neighbours[q]);
      g.row(2 * q) << p.x(), p.y(), 1, 0;
      g.row(2 * q + 1) << p.y(), -p.x(), 0, 1;
    }
    e.similarity = (g.transpose() * g).ldlt().solve(g.transpose());
    e.rest = v.col(e.j) - v.col(e.i);
    // e' - T e with T from (c, s) = similarity rows 0, 1 applied to v':
    // T e = [[ex, ey], [ey, -ex]] (c, s).
    Eigen::Matrix<double, 2, 2> emat;
    emat << e.rest.x(), e.rest.y(), e.rest.y(), -e.rest.x();
    e.h = -emat * e.similarity.topRows(2);
    e.h(0, 0) -= 1;  // -v_i'
    e.h(1, 1) -= 1;
    e.h(0, 2) += 1;  // +v_j'
    e.h(1, 3) += 1;
    edges.push_back(std::move(e));
  }

  return edges;
}
}  // namespace

void ArapOptions::Check() const { CMOTION_CHECK(handle_weight > 0) << "ArapOptions.handle_weight"; }

ArapDeformer::ArapDeformer(const TriangleMesh& rest, std::vector<int> handles,
                           const ArapOptions& options)
    : ArapDeformer(rest, handles, std::vector<double>(handles.size(), 1.0), options) {}

ArapDeformer::ArapDeformer(const TriangleMesh& rest, std::vector<int> handles,
                           std::vector<double> weights, const ArapOptions& options)
    : impl_(std::make_unique<Impl>()), handles_(std::move(handles)) {
  options.Check();
  CMOTION_CHECK_EQ(weights.size(), handles_.size()) << "one weight per handle";
  const int v_count = static_cast<int>(rest.vertices.cols());
  CMOTION_CHECK_GE(v_count, 3);
  CMOTION_CHECK_GE(handles_.size(), 2u) << "ARAP needs at least two handles";
  for (int h : handles_) CMOTION_CHECK(h >= 0 && h < v_count) << "handle " << h;
  impl_->vertex_count = v_count;
  impl_->weights.reserve(weights.size());
  for (double w : weights) {
    CMOTION_CHECK(w > 0) << "handle weight " << w;
    impl_->weights.push_back(options.handle_weight * w);
  }

  impl_->edges = EdgesOf(rest);

  // Step 1 normal equations: Σ H_kᵀ H_k + ω Σ_handles I.
  std::vector<Eigen::Triplet<double>> t1, t2;
  for (const Edge& e : impl_->edges) {
    const Eigen::MatrixXd hth = e.h.transpose() * e.h;
    const int nn = static_cast<int>(e.neighbours.size());
    for (int a = 0; a < 2 * nn; ++a) {
      for (int b = 0; b < 2 * nn; ++b) {
        t1.emplace_back(2 * e.neighbours[a / 2] + a % 2, 2 * e.neighbours[b / 2] + b % 2,
                        hth(a, b));
      }
    }
    // Step 2: |v_j - v_i - R e|², one coordinate at a time.
    t2.emplace_back(e.i, e.i, 1.0);
    t2.emplace_back(e.j, e.j, 1.0);
    t2.emplace_back(e.i, e.j, -1.0);
    t2.emplace_back(e.j, e.i, -1.0);
  }
  for (std::size_t k = 0; k < handles_.size(); ++k) {
    const int h = handles_[k];
    const double w = impl_->weights[k];
    t1.emplace_back(2 * h, 2 * h, w);
    t1.emplace_back(2 * h + 1, 2 * h + 1, w);
    t2.emplace_back(h, h, w);
  }
  Eigen::SparseMatrix<double> a1(2 * v_count, 2 * v_count), a2(v_count, v_count);
  a1.setFromTriplets(t1.begin(), t1.end());
  a2.setFromTriplets(t2.begin(), t2.end());
  impl_->step1.compute(a1);
  impl_->step2.compute(a2);
  CMOTION_CHECK(impl_->step1.info() == Eigen::Success) << "ARAP step 1 factorization failed";
  CMOTION_CHECK(impl_->step2.info() == Eigen::Success) << "ARAP step 2 factorization failed";
}

ArapDeformer::~ArapDeformer() = default;

Points2 ArapDeformer::SolveSimilarity(const Points2& targets) const {
  CMOTION_CHECK_EQ(targets.cols(), static_cast<Eigen::Index>(handles_.size()));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * impl_->vertex_count);
  for (std::size_t k = 0; k < handles_.size(); ++k) {
    rhs(2 * handles_[k]) += impl_->weights[k] * targets(0, k);
    rhs(2 * handles_[k] + 1) += impl_->weights[k] * targets(1, k);
  }
  const Eigen::VectorXd x = impl_->step1.solve(rhs);
  return Eigen::Map<const Points2>(x.data(), 2, impl_->vertex_count);
}

Points2 ArapDeformer::Solve(const Points2& targets) const {
  const Points2 first = SolveSimilarity(targets);
  // Each edge's rotation from its neighbourhood in the step-1 result.
  Eigen::VectorXd bx = Eigen::VectorXd::Zero(impl_->vertex_count);
  Eigen::VectorXd by = Eigen::VectorXd::Zero(impl_->vertex_count);
  for (const Edge& e : impl_->edges) {
    const int nn = static_cast<int>(e.neighbours.size());
    Eigen::VectorXd stacked(2 * nn);
    for (int q = 0; q < nn; ++q) stacked.segment<2>(2 * q) = first.col(e.neighbours[q]);
    const Eigen::Vector4d cs = e.similarity * stacked;
    const double norm = std::hypot(cs(0), cs(1));
    Eigen::Matrix2d r = Eigen::Matrix2d::Identity();
    if (norm > 1e-12) r << cs(0) / norm, cs(1) / norm, -cs(1) / norm, cs(0) / norm;
    const Eigen::Vector2d target = r * e.rest;
    bx(e.j) += target.x();
    bx(e.i) -= target.x();
    by(e.j) += target.y();
    by(e.i) -= target.y();
  }
  for (std::size_t k = 0; k < handles_.size(); ++k) {
    bx(handles_[k]) += impl_->weights[k] * targets(0, k);
    by(handles_[k]) += impl_->weights[k] * targets(1, k);
  }
  Points2 out(2, impl_->vertex_count);
  out.row(0) = impl_->step2.solve(bx).transpose();
  out.row(1) = impl_->step2.solve(by).transpose();
  return out;
}

}  // namespace cmotion
