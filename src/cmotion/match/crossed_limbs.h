// Crossed limbs between two frames of one video: the final stage's
// alignment keeps the cyclic order of the contour, but when a walker's legs
// pass each other the back leg becomes the front one (or the lower legs
// cross inside one blob), and the true matches of the two legs' stretches
// come in the other order on the second contour. This step finds such a
// pair of stretches by their colours and realigns them swapped where that
// costs less (docs/paper-map.md: "Crossed limbs").
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"
#include "cmotion/match/stretch_costs.h"

namespace cmotion {

/// Rows of colours, one per contour point or dense position.
using ColourRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct LimbSwapOptions {
  /// A split is where two limbs meet: a concave root of either contour,
  /// turning inwards by more than min_turn radians over ±4 points.
  double min_turn = 1.0;
  /// Roots in the top `skip_top` of the outline's height (image rows, the
  /// head up) are not tried: there the arms meet the head, whose skin is the
  /// hands' colour, and a swap exchanged a raised hand with the head (the
  /// jumping jack five apart 0.872 without the step, 0.854 with every root,
  /// 0.871 without those in the top quarter).
  double skip_top = 0.25;
  /// For a root of a, b's side of the split is tried at the alignment of
  /// each 4th point of a within ±split_reach of it (where the legs part on
  /// b need not be where a's root is aligned when b's legs overlap).
  int split_reach = 16;
  /// For a root of b, a's side of the split is tried at every 2nd point
  /// within ±row_reach of the point aligned to it.
  int row_reach = 8;
  /// Splits realigned, the most promising by their mean colours first.
  int candidates = 10;
  /// Taken when the swapped alignment costs less than the kept one by more
  /// than `margin` per point moved (negative: the swap is preferred by that
  /// much, which makes up for the material each leg hides on the other
  /// contour).
  double margin = -0.05;
  /// Weight of the shape contexts in the cost of the two hypotheses (the
  /// colours' and turns' weights are 1): the shape contexts see the limbs'
  /// places in the figure change, which is what a swap is.
  double context_weight = 0.3;
};

/// Realigns the points of contour a (n_a points) on the dense positions of
/// contour b (u per sample of b's n_b, m = u n_b) where two of a's limbs
/// are found swapped on b. `pos` holds each point's unrolled dense position
/// as the order-preserving alignment left it and is rewritten for the
/// points moved; `colour_a` (n_a rows) and `colour_b` (m rows) are the
/// colours just inside each outline; `local(i, k)` is the cost of a's point
/// i at dense position k (0 <= k < m), with the shape contexts weighed by
/// options.context_weight; `costs` are the final stage's, the kept alignment
/// searched within costs.band of the one found. Returns the points moved, in a's order (none:
/// nothing swapped).
std::vector<int> SwapCrossedLimbs(const Contour& a, const Contour& b, int u,
                                  const ColourRows& colour_a, const ColourRows& colour_b,
                                  const std::function<double(int, int)>& local,
                                  const LimbSwapOptions& options, const StretchCosts& costs,
                                  std::vector<double>* pos);

/// The points of the closed contour c where it turns inwards by more than
/// min_turn radians over ±span points, each the deepest within ±span,
/// deepest first, at most `count`; none in the top `skip_top` of c's height
/// (y growing downwards).
std::vector<int> ConcaveRoots(const Contour& c, int span, double min_turn, int count,
                              double skip_top = 0);

}  // namespace cmotion
