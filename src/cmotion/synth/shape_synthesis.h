// Shape synthesis (paper §II.B.1, eq. 10–11): the photo's contour S_1 moved
// to follow the reference motion, S_t for every frame t, always from the
// rest pose S_1 (no drift).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "cmotion/core/types.h"

namespace cmotion {

enum class Synthesis {
  /// Every photo point moves by its reference partner's displacement from
  /// frame 0 to t, scaled by the height ratio.
  kDisplacement,
  /// Eq. 11 per contour segment: each photo segment C^i is rotated and
  /// scaled by the similarity that carries its reference partner's segment
  /// from frame 0 to t (estimated over a window of reference points, so it
  /// is stable), and the segments are assembled into a closed contour by
  /// least squares with a weak pull of every point towards its displacement
  /// target (which fixes the translations d of eq. 11 and cannot blow up).
  kSegments,
};

struct ShapeSynthesisOptions {
  /// The default is the one that measured best (docs/paper-map.md).
  Synthesis method = Synthesis::kDisplacement;
  /// kSegments: the similarity of a segment is fitted to the reference
  /// points within `window` samples of its partner.
  int window = 4;
  /// kSegments: the segments' scale s of eq. 11 (false: rotation only).
  bool scale = true;
  /// kSegments: weight of each point's pull towards its displacement target
  /// against the weight 1 of each segment's vector.
  double anchor_weight = 0.05;
  void Check() const;
};

class ShapeSynthesizer {
 public:
  /// `photo`: S_1 (2 by n, closed). `partner_index(i)`: photo point i's
  /// partner on the reference as a fractional sample index into the
  /// reference trajectories (n_ref points each). `height_ratio`: photo
  /// height over reference height.
  ShapeSynthesizer(const Contour& photo, const Eigen::VectorXd& partner_index, int n_ref,
                   double height_ratio, const ShapeSynthesisOptions& options = {});

  /// S_t from the reference trajectories at frame 0 (`ref0`) and frame t
  /// (`ref_t`), both 2 by n_ref.
  Points2 Synthesize(const Points2& ref0, const Points2& ref_t) const;

  /// Every photo point's partner on the reference frame `ref` (2 by n_ref).
  Points2 PartnerPoints(const Points2& ref) const;

 private:
  Eigen::Vector2d Partner(const Points2& ref, int i) const;

  Contour photo_;
  Eigen::VectorXd partner_;
  int n_ref_;
  double ratio_;
  ShapeSynthesisOptions options_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace cmotion
