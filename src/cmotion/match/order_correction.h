// Eq. 3–4 of the paper (§II.A.1): the matches of a one-to-one assignment
// that break the contours' cyclic order (error-matches, eq. 3), and their
// re-estimation against the thin-plate spline of the others (eq. 4).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"

namespace cmotion {

/// Eq. 3 on a closed contour: the largest set of indices i (in a's cyclic
/// order) whose matches `match[i]` (indices into a cycle of `target_size`,
/// -1 = none) are in the same cyclic order. Returns true for the members.
/// Exact: every rotation of a is tried, O(n² log n).
std::vector<bool> LongestCyclicOrderedSubset(const std::vector<int>& match, int target_size);

/// For the outliers `outliers` (in order), strictly increasing candidates
/// among `candidates` (in cyclic order) minimizing the summed cost(o, c);
/// when there are fewer candidates than outliers, candidates may repeat
/// (non-decreasing). Dynamic programming, O(k m). -1 for each when none.
std::vector<int> MonotoneChoice(const std::vector<int>& outliers,
                                const std::vector<int>& candidates, const Eigen::MatrixXd& cost);

/// At most `limit` of `indices`, evenly spread: TPS control points (the fit
/// is cubic in their number; a smooth warp of a contour needs no more).
std::vector<int> EvenlySpread(const std::vector<int>& indices, int limit);

/// Eq. 4's TPS: at most this many of the inliers (25 measured as 100 to
/// 0.0001 in the final accuracy, at a 64th of the solve: docs/paper-map.md).
inline constexpr int kMaxOrderControlPoints = 25;

/// Eq. 3–4 on the assignment `assignment` (an index into b per point of a):
/// `error_match` marks the points outside the longest cyclically ordered
/// subset; `corrected` is π', each run of error-matches between two inliers
/// re-estimated inside the gap their matches leave on b, nearest to the TPS
/// (smoothing `tps_lambda`) of the inliers, keeping the cyclic order.
struct OrderCorrection {
  std::vector<bool> error_match;
  std::vector<int> corrected;
};
OrderCorrection CorrectCyclicOrder(const Contour& a, const Contour& b,
                                   const std::vector<int>& assignment, double tps_lambda);

}  // namespace cmotion
