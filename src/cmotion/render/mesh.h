// A triangle mesh of a silhouette (the paper's Fig. 8a), in the image frame.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"

namespace cmotion {

struct TriangleMesh {
  /// 2 by V vertex positions, pixels. The first `boundary_handles` columns
  /// are the contour points the mesh was built from, in contour order.
  Points2 vertices;
  /// 3 by F vertex indices, each triangle with positive signed area in
  /// image coordinates (the contour convention of contour/contour.h).
  Eigen::Matrix<int, 3, Eigen::Dynamic> triangles;
  int boundary_handles = 0;
};

struct TriangulateOptions {
  /// Mesh_2 shape bound B (0.125 ⇒ smallest angle ≥ 20.7°).
  double shape_bound = 0.125;
  /// Longest edge allowed, in units of the contour's mean point spacing.
  double max_edge_spacings = 1.5;
  void Check() const;
};

/// Constrained conforming Delaunay triangulation of the closed contour
/// `contour` (2 by n, simple polygon) with Delaunay refinement (CGAL Mesh_2):
/// contour points are the first n vertices; refinement may add vertices on
/// the contour's edges and inside. Triangles are oriented with positive
/// signed area in image coordinates (as the contour). Throws InputError when
/// the contour is degenerate or self-intersecting.
TriangleMesh TriangulateContour(const Contour& contour, const TriangulateOptions& options = {});

/// Smallest interior angle of any triangle, degrees.
double MinimumAngleDegrees(const TriangleMesh& mesh);

}  // namespace cmotion
