// The costs of the final stage's alignment (match/correspondence.cc): a's
// point i against b's dense position k (u per sample of b, m = u n_b), from
// the shape contexts (eq. 2's χ² at b's samples, the dense positions' own
// histograms or costs linear between samples), the local turning angles,
// and, for two frames of one video, the colours just inside the outlines.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/crossed_limbs.h"
#include "cmotion/match/shape_context.h"

namespace cmotion {

/// The cost of each cell (a's point, b's dense position) of the final
/// stage's alignment, and of the crossed-limbs step's, for one pair of
/// described contours.
class AlignmentCosts {
 public:
  /// The costs of da's points against db densified `options.density` times;
  /// `cost` is eq. 2's χ² between their samples; colours are used when
  /// `use_appearance` (both contours carry them).
  AlignmentCosts(const DescribedContour& da, const DescribedContour& db,
                 const Eigen::MatrixXd& cost, const CorrespondenceOptions& options,
                 bool use_appearance);

  int u() const { return u_; }
  /// The number of dense positions, m.
  int m() const { return m_; }
  /// b's dense positions, 2 by m.
  const Contour& dense() const { return dense_; }
  const ColourRows& colour_a() const { return colour_a_; }
  const ColourRows& colour_b() const { return colour_b_; }

  /// Shape-context cost: dense positions k = u j are b's samples
  /// (cost(i, j)); the others get their own histograms, or, with
  /// interpolate_costs, costs linear between samples.
  double ShapeContext(int i, int k) const {
    const int j = k / u_, f = k - j * u_;
    if (f == 0) return cost_(i, j);
    if (!options_.interpolate_costs) return (*between_chi_)(i, j * (u_ - 1) + f - 1);
    const double w = static_cast<double>(f) / u_;
    return (1 - w) * cost_(i, j) + w * cost_(i, (j + 1) % nb_);
  }
  /// turning_weight × the squared differences of the turns (wrapped to ±π).
  double Turning(int i, int k) const {
    const double* ta = turn_a_.data() + static_cast<std::ptrdiff_t>(i) * kTurnScales;
    const double* tb = turn_b_.data() + static_cast<std::ptrdiff_t>(k) * kTurnScales;
    double sum = 0;
    for (int s = 0; s < kTurnScales; ++s) {
      // Turns of ±π (a cusp) are the same turn: differences wrap to ±π.
      double d = ta[s] - tb[s];
      d = d > std::numbers::pi ? d - 2 * std::numbers::pi : d;
      d = d < -std::numbers::pi ? d + 2 * std::numbers::pi : d;
      sum += d * d;
    }
    return options_.turning_weight * sum;
  }
  /// appearance_weight × the squared difference of the colours.
  double Appearance(int i, int k) const {
    const double* fa = colour_a_.data() + static_cast<std::ptrdiff_t>(i) * features_;
    const double* fb = colour_b_.data() + static_cast<std::ptrdiff_t>(k) * features_;
    double sum = 0;
    for (int f = 0; f < features_; ++f) sum += (fa[f] - fb[f]) * (fa[f] - fb[f]);
    return options_.appearance_weight * sum;
  }
  /// The alignment's cost of a cell: shape contexts, turns, colours.
  double Cell(int i, int k) const {
    double c =
        options_.turning_weight > 0 ? ShapeContext(i, k) + Turning(i, k) : ShapeContext(i, k);
    if (use_appearance_) c += Appearance(i, k);
    return c;
  }
  /// The crossed-limbs step's cost (SwapCrossedLimbs' `local`): the shape
  /// contexts weighed by limbs.context_weight, the colours, the turns.
  double Limbs(int i, int k) const {
    double c = options_.limbs.context_weight * ShapeContext(i, k) + Appearance(i, k);
    if (options_.turning_weight > 0) c += Turning(i, k);
    return c;
  }

  /// Cell(i, k) computed once for the cells of a band: row i's
  /// `half_width` dense positions either side of centre[i] (cyclic; all of
  /// them when that covers the contour). The two passes of a round, and the
  /// refinement round after them, read mostly the same cells.
  void KeepBand(const std::vector<int>& centre, int half_width);
  double Cached(int i, int k) {
    const int offset = CyclicIndex(k - cache_lo_[i], m_);
    if (offset >= cache_width_) return Cell(i, k);
    double& c = cell_cost_[static_cast<std::size_t>(i) * cache_width_ + offset];
    if (c == kNotComputed) c = Cell(i, k);
    return c;
  }

 private:
  static constexpr int kTurnScales = 3;
  // Marks a cost not yet computed (χ² costs are >= 0 up to rounding).
  static constexpr double kNotComputed = -1e30;

  void DescribeBetweenSamples(const DescribedContour& da, const DescribedContour& db);
  void InterpolateColours(const DescribedContour& da, const DescribedContour& db);

  const Eigen::MatrixXd& cost_;
  const CorrespondenceOptions& options_;
  bool use_appearance_;
  int u_, nb_, m_;
  Contour dense_;
  // Between-sample costs, na by (u - 1) nb (dense k = u j + f is column
  // j (u - 1) + f - 1), computed when the alignment asks for them.
  std::optional<ChiSquaredPairs> between_chi_;
  TurningMatrix turn_a_, turn_b_;
  // Colours at the dense positions, linear between b's samples (rows of a
  // row-major matrix, so that each cost reads two contiguous rows).
  ColourRows colour_a_, colour_b_;
  int features_ = 0;
  std::vector<double> cell_cost_;
  std::vector<int> cache_lo_;
  int cache_width_ = 0;
};

}  // namespace cmotion
