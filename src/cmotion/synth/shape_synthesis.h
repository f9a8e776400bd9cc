// Shape synthesis (paper §II.B.1, eq. 10–11): the photo's contour S_1 moved
// to follow the reference motion, S_t for every frame t, always from the
// rest pose S_1 (no drift).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "cmotion/core/types.h"

namespace cmotion {

enum class Synthesis {
  /// Every photo point moves by its reference partner's displacement from
  /// frame 0 to t, scaled by the height ratio.
  kDisplacement,
  /// Displacement transfer with the lever of the photo's own proportions:
  /// the reference root's displacement is scaled by the height ratio, the
  /// rest of each partner's displacement (the turn of the limbs and torso
  /// about the root) by the local length ratio of the photo's contour to
  /// the reference's around the point, so a longer leg swings its foot
  /// farther (docs/paper-map.md).
  kLever,
  /// Eq. 11 per contour segment: each photo segment C^i is rotated and
  /// scaled by the similarity that carries its reference partner's segment
  /// from frame 0 to t (estimated over a window of reference points, so it
  /// is stable), and the segments are assembled into a closed contour by
  /// least squares with a weak pull of every point towards its displacement
  /// target (which fixes the translations d of eq. 11 and cannot blow up).
  kSegments,
};

/// The names on the command line ("displacement", "lever", "segments").
const std::vector<std::string>& SynthesisNames();
/// The formulation named `name` (one of SynthesisNames()).
Synthesis SynthesisByName(const std::string& name);

struct ShapeSynthesisOptions {
  /// The default is the one that measured best (docs/paper-map.md).
  Synthesis method = Synthesis::kLever;
  /// kSegments: the similarity of a segment is fitted to the reference
  /// points within `window` samples of its partner (kLever: the turn that
  /// width_turn applies).
  int window = 4;
  /// kSegments: the segments' scale s of eq. 11 (false: rotation only).
  bool scale = true;
  /// kSegments: weight of each point's pull towards its displacement target
  /// against the weight 1 of each segment's vector.
  double anchor_weight = 0.05;
  /// kLever: the local length ratio is measured over `lever_window` times
  /// the contour's points on each side of a point (about a limb's length),
  /// and kept within [lever_min, lever_max] times the height ratio.
  double lever_window = 0.2;
  double lever_min = 0.7;
  double lever_max = 1.5;
  /// kLever: beyond those limits the scale goes back to the height ratio,
  /// linearly over this many times the limit's distance from 1 (at 1: the
  /// height ratio itself from 2 and under 0.4 times it); 0: held at the
  /// limit. Never beyond on the figure generator's cases, so their frames
  /// are the same either way; on real photos matched to another pose or
  /// view it moves their parts less than the limit would
  /// (docs/notes/real-footage.md).
  double lever_taper = 1.0;
  /// kLever: the part of each photo point's offset across its outline from
  /// where the lever puts its partner (a thinner or thicker limb than the
  /// reference's) is turned by this fraction of the partner window's turn
  /// from frame 0 to t, so the limb keeps its own width as it swings. 1 is
  /// exact for a rigid turn; 0.5 measures best (docs/paper-map.md); 0: off.
  double width_turn = 0.5;
  void Check() const;
};

struct RootTrackOptions {
  /// The root at frame 0: at the median x of the contour, this fraction of
  /// its height above its lowest point (a standing person's hip).
  double hip_height = 0.55;
  /// Huber threshold of the distance residuals, in contour heights.
  double huber = 0.02;
  int iterations = 20;
  void Check() const;
};

/// The root of a figure at rest: at the median x of `points`, `hip_height`
/// of their height above their lowest point (a standing person's hip).
Eigen::Vector2d RestRoot(const Points2& points, double hip_height);

/// The reference's root through its trajectories (m frames of 2 by n
/// points): at frame 0 from RootTrackOptions::hip_height, then in each frame
/// the point whose distances to the trajectory points best keep their
/// frame-0 values (robust Gauss–Newton, Huber weights): the torso and the
/// thighs keep their distances to the hip, the parts beyond the knees and
/// elbows, which do not, weigh less. Returns m positions.
std::vector<Eigen::Vector2d> TrackRoot(const std::vector<Points2>& trajectories,
                                       const RootTrackOptions& options = {});

class ShapeSynthesizer {
 public:
  /// `photo`: S_1 (2 by n, closed). `partner_index(i)`: photo point i's
  /// partner on the reference as a fractional sample index into the
  /// reference trajectories (n_ref points each). `height_ratio`: photo
  /// height over reference height.
  ShapeSynthesizer(const Contour& photo, const Eigen::VectorXd& partner_index, int n_ref,
                   double height_ratio, const ShapeSynthesisOptions& options = {},
                   const RootTrackOptions& root_options = {});

  /// S_t from the reference trajectories at frame 0 (`ref0`) and frame t
  /// (`ref_t`), both 2 by n_ref, and the reference root's displacement
  /// from frame 0 to t (TrackRoot; used by kLever only).
  Points2 Synthesize(const Points2& ref0, const Points2& ref_t,
                     const Eigen::Vector2d& root_shift) const;

  /// Every photo point's partner on the reference frame `ref` (2 by n_ref).
  Points2 PartnerPoints(const Points2& ref) const;

  /// The share of the photo's points whose local length ratio to their
  /// partners on `ref0` lies outside [lever_min, lever_max] times the height
  /// ratio (kLever keeps it there): the photo's outline there is much longer
  /// or shorter than the reference's it is matched to — another pose or
  /// view, or limbs that the reference's silhouette merges.
  double BeyondLeverLimits(const Points2& ref0) const;

 private:
  // The local length ratios, unclamped (+inf where the partners do not
  // advance).
  Eigen::VectorXd LocalLengthRatios(const Points2& ref0) const;
  Eigen::Vector2d Partner(const Points2& ref, int i) const;
  // kLever: each photo point's local length ratio to the reference.
  Eigen::VectorXd LeverScales(const Points2& ref0) const;

  Contour photo_;
  Eigen::VectorXd partner_;
  int n_ref_;
  double ratio_;
  ShapeSynthesisOptions options_;
  RootTrackOptions root_options_;
  Eigen::Vector2d photo_root_;  // RestRoot of S_1
  Points2 normals_;             // unit normals of S_1
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace cmotion
