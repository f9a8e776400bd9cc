// As-rigid-as-possible shape manipulation, the two-step edge-based method of
// Igarashi & Igarashi (JGT 2009) that the paper's eq. 12–13 use: a
// similarity step over each edge's neighbourhood {i, j, l, r} (eq. 13), then
// a scale-adjustment step that fits every edge to its rest vector rotated by
// that neighbourhood's rotation (eq. 12), with soft handle constraints of
// weight ω.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"
#include "cmotion/render/mesh.h"

namespace cmotion {

struct ArapOptions {
  /// ω of eq. 12, relative to the edge terms.
  double handle_weight = 1000.0;
  void Check() const;
};

/// Precompute (factor both steps' normal equations for a mesh and a set of
/// handle vertices) then solve each frame by back-substitution.
class ArapDeformer {
 public:
  /// `handles`: indices of the constrained vertices, each held with weight ω.
  ArapDeformer(const TriangleMesh& rest, std::vector<int> handles, const ArapOptions& options = {});
  /// Handle k held with weight ω · `weights[k]` (> 0; one per handle): soft
  /// handles (interior targets) beside firm ones (the contour's).
  ArapDeformer(const TriangleMesh& rest, std::vector<int> handles, std::vector<double> weights,
               const ArapOptions& options = {});
  ~ArapDeformer();
  ArapDeformer(const ArapDeformer&) = delete;
  ArapDeformer& operator=(const ArapDeformer&) = delete;

  /// Deformed vertex positions (2 by V) for handle targets (2 by #handles,
  /// in the order given to the constructor).
  Points2 Solve(const Points2& handle_targets) const;
  /// The similarity step alone (step 1), for inspection and tests.
  Points2 SolveSimilarity(const Points2& handle_targets) const;

  const std::vector<int>& handles() const { return handles_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<int> handles_;
};

}  // namespace cmotion
