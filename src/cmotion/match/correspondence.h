// Posture correspondence (paper §II.A.1): shape-context assignment (eq. 1–2),
// error-match detection by cyclic order (eq. 3), TPS re-estimation of the
// error-matches (eq. 4; match/order_correction.h), and a sub-sample
// refinement on the target contour (an order-preserving alignment,
// match/cycle_alignment.h, on the costs of match/alignment_costs.h).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/match/crossed_limbs.h"
#include "cmotion/match/order_correction.h"  // LongestCyclicOrderedSubset (eq. 3)
#include "cmotion/match/shape_context.h"

namespace cmotion {

struct CorrespondenceOptions {
  ShapeContextOptions shape_context;
  /// Eq. 3–4: detect the points outside the longest cyclically
  /// order-preserving subset and re-estimate them with a TPS.
  bool correct_order = true;
  /// TPS smoothing λ (normalized units) for re-estimation and refinement.
  double tps_lambda = 0.5;
  /// Final stage: an order-preserving alignment of the two cycles on the
  /// shape-context costs that, unlike the one-to-one assignment, lets a
  /// stretch of one contour map onto a longer or shorter stretch of the
  /// other; each point's match is the mean of the target samples aligned to
  /// it, so matches fall between samples (see docs/paper-map.md).
  bool subsample = true;
  /// The alignment runs against b resampled `density` times more densely
  /// (the resolution of the final matches, in fractions of a sample).
  int density = 2;
  /// Costs against the dense points: interpolated between b's samples
  /// instead of from the dense points' own histograms (faster; see
  /// docs/paper-map.md for the measured difference).
  bool interpolate_costs = false;
  /// The alignment searches each point's match within `band` samples of
  /// its eq. 4 match (of the previous round's, when refining); 0: the whole
  /// contour.
  int band = 10;
  /// Weight of the local turning angles in the alignment cost: the squared
  /// differences, in radians, of the contour's turn over ±1, 2 and 4
  /// samples at the point of a and at the dense position of b. They pin
  /// knees, heels and armpits along the outline, which the coarse inner
  /// bins of the shape contexts do not (docs/paper-map.md). 0: none.
  double turning_weight = 0.2;
  /// Weight of the colours in the alignment cost: the squared difference
  /// of the colours just inside the outline (DescribedContour::appearance,
  /// in [0, 1] per channel and depth), for two frames of one video. Used
  /// only when both contours carry colours; with masks alone the cost is
  /// the shapes' (docs/paper-map.md).
  double appearance_weight = 3;
  /// Weight of the squared relative stretch of each alignment step.
  double stretch_penalty = 0.2;
  /// Gaps in the alignment: a step may skip a stretch of b longer than two
  /// samples (material of b that a does not show) at gap_open plus
  /// gap_extend per skipped sample. gap_open 0: no gaps.
  double gap_open = 1;
  double gap_extend = 0.05;
  /// Gaussian smoothing of the final match positions along the source, in
  /// samples; 0: none.
  double smoothing = 1.0;
  /// Refinement rounds: warp the source by the TPS of the current matches
  /// and realign on shape-context cost plus `geometric_weight` times the
  /// squared distance (in target sample spacings) of the warped source
  /// point to each target point, in one alignment pass (skipped for pairs
  /// with colours unless refine_with_appearance).
  int refine_iterations = 1;
  double geometric_weight = 0.02;
  /// The refinement warp: a TPS on `refine_control_points` of the source's
  /// points, evenly spread, with smoothing λ (of their summed squared
  /// misfit; a few stiff points measured better than many soft ones, and
  /// cost 1/64 of the fit: docs/paper-map.md).
  int refine_control_points = 25;
  double refine_lambda = 10.0;
  /// Refinement rounds also when both contours carry colours (two frames
  /// of one video). Off: such pairs are held by their colours, and the
  /// warp's pull, which helps one pose on two bodies, costs frames far
  /// apart in time (docs/paper-map.md).
  bool refine_with_appearance = false;
  /// Crossed limbs, for pairs with colours: where two of a's limbs (two
  /// legs at the crotch) are found the other way round on b, the back leg
  /// become the front one, they are realigned swapped (match/crossed_limbs.h,
  /// docs/paper-map.md).
  bool swap_limbs = true;
  LimbSwapOptions limbs;
  void Check() const;
};

/// Matches from the points of contour a (2 by n_a) to contour b (2 by n_b),
/// one per point of a, in a's order.
struct Correspondence {
  /// Eq. 1: π(i), the index in b assigned to a_i (-1 for a dummy when
  /// n_a > n_b).
  std::vector<int> assignment;
  /// Eq. 3: true where a_i's match breaks the cyclic order.
  std::vector<bool> error_match;
  /// Eq. 4: π'(i) after re-estimating the error-matches (an index in b).
  std::vector<int> corrected;
  /// Final match of a_i as arc length along b's closed polygon.
  Eigen::VectorXd target_arc;
  /// Final matched points on b, 2 by n_a.
  Points2 target_points;
  /// True where a_i was realigned by the crossed-limbs step (its limb found
  /// on the other limb's side of b; CorrespondenceOptions::swap_limbs).
  std::vector<bool> swapped;
};

/// Runs the stages of `options` on contours a and b (closed, same
/// orientation, at least 8 points each).
Correspondence Correspond(const Contour& a, const Contour& b,
                          const CorrespondenceOptions& options = {});

/// A contour with its shape contexts, for matching one contour against
/// several (a sequence's frames) without describing it again each time.
struct DescribedContour {
  Contour points;
  Eigen::MatrixXd histograms;  // ShapeContexts(points, options.shape_context)
  /// Optional (empty: none): n by 3 × depths colours in [0, 1] of the image
  /// just inside the outline at each point (ContourAppearance).
  Eigen::MatrixXd appearance;
};
DescribedContour Describe(const Contour& points, const CorrespondenceOptions& options = {});

/// The colours of `image` (CV_8UC3 or CV_8UC4, BGR) at each point of the
/// closed contour `points` moved inwards along its normal by each of
/// `depths` pixels (bilinear), in [0, 1]: n by 3 × depths. The points and
/// their normals are taken on the contour smoothed over `smoothing` samples
/// (SmoothClosed; 0: as they are): on a noisy outline the samples then stay
/// inside the figure (with ±2 px boundary jitter, 5-apart pairs 0.820 →
/// 0.830 in `measure correspondence`; docs/paper-map.md).
inline const std::vector<double> kAppearanceDepths = {1.5, 3.0, 5.0};
inline constexpr double kAppearanceSmoothing = 1.0;
Eigen::MatrixXd ContourAppearance(const Contour& points, const cv::Mat& image,
                                  const std::vector<double>& depths = kAppearanceDepths,
                                  double smoothing = kAppearanceSmoothing);

/// Correspond on described contours (described with the same options):
/// the same result as Correspond(a.points, b.points, options).
Correspondence Correspond(const DescribedContour& a, const DescribedContour& b,
                          const CorrespondenceOptions& options = {});

/// The final stage alone: a's points aligned with b within `options.band`
/// samples of `prior` (an index into b per point of a, in cyclic order), on
/// shape-context costs. Eq. 1–4 are skipped: `assignment` and `corrected`
/// are the prior.
Correspondence CorrespondNear(const Contour& a, const Contour& b, const std::vector<int>& prior,
                              const CorrespondenceOptions& options = {});
Correspondence CorrespondNear(const DescribedContour& a, const DescribedContour& b,
                              const std::vector<int>& prior,
                              const CorrespondenceOptions& options = {});

/// The signed turn of the closed contour `points` at each point over spans
/// of `unit` × 1, 2, 4, … points (`scales` of them): the angle (radians,
/// positive at convex corners of a contour with positive SignedArea2) from the chord arriving from
/// point i − span to the chord leaving for point i + span, both on the contour smoothed over span /
/// 2 points so that boundary noise at the chords' ends does not turn them. n by scales.
using TurningMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
TurningMatrix TurningAngles(const Contour& points, int unit, int scales);

}  // namespace cmotion
