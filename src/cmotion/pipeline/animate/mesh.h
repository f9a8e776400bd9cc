// animate's mesh (paper §II.B.2, eq. 12-13): the photo's contour
// triangulated (CCDT) with its boundary vertices as handles, the ARAP
// deformer factored once, and each frame's mesh solved onto its
// synthesized contour.
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/mesh.h"

namespace cmotion {

struct AnimateTimings;

/// The photo's mesh and its ARAP deformer (precompute, then a solve a
/// frame).
class PhotoMesh {
 public:
  /// Triangulates S_1 (`contour`) and factors the deformer; `timings` gets
  /// the triangulation's and the factorization's seconds.
  PhotoMesh(const Contour& contour, AnimateTimings* timings);

  /// The mesh's vertices for output frame `t` with synthesized contour
  /// `targets` (2 by n): frame 0 is the photo's own mesh.
  Points2 Deform(int t, const Points2& targets) const;

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  TriangleMesh mesh_;
  std::unique_ptr<const ArapDeformer> arap_;
};

/// The share of `vertices` (2 by V) outside a picture of `size` by more
/// than 2 px (0 for none).
double ShareOutside(const Points2& vertices, cv::Size size);

/// The mesh's edges, drawn anti-aliased on `frame` (CV_8UC4) with the
/// contour edges (the handles) in their own colour (Figs. 8 and 10).
void DrawMesh(const TriangleMesh& mesh, const Points2& vertices, cv::Mat* frame);

}  // namespace cmotion
