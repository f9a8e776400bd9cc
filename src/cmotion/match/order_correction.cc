#include "cmotion/match/order_correction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/core/check.h"
#include "cmotion/match/tps.h"

namespace cmotion {
namespace {

// Longest strictly increasing subsequence of `values` (entries < 0 are
// skipped); returns the positions of its members.
std::vector<int> LongestIncreasing(const std::vector<int>& values) {
  std::vector<int> tail_value, tail_pos, parent(values.size(), -1);
  for (int k = 0; k < static_cast<int>(values.size()); ++k) {
    const int v = values[k];
    if (v < 0) continue;
    const int slot = static_cast<int>(std::lower_bound(tail_value.begin(), tail_value.end(), v) -
                                      tail_value.begin());
    if (slot > 0) parent[k] = tail_pos[slot - 1];
    if (slot == static_cast<int>(tail_value.size())) {
      tail_value.push_back(v);
      tail_pos.push_back(k);
    } else {
      tail_value[slot] = v;
      tail_pos[slot] = k;
    }
  }
  std::vector<int> members;
  for (int k = tail_pos.empty() ? -1 : tail_pos.back(); k >= 0; k = parent[k]) members.push_back(k);
  std::reverse(members.begin(), members.end());
  return members;
}

// The points of a strictly between inliers i_prev and i_next (a run of
// error-matches) and their candidates: b's points strictly between the
// inliers' matches, or those two matches when none lie between.
struct ErrorRun {
  std::vector<int> points, candidates;
};
ErrorRun RunBetween(int i_prev, int i_next, int na, int nb, const std::vector<int>& assignment) {
  ErrorRun run;
  for (int i = (i_prev + 1) % na; i != i_next; i = (i + 1) % na) run.points.push_back(i);
  if (run.points.empty()) return run;
  const int j_prev = assignment[i_prev], j_next = assignment[i_next];
  for (int j = (j_prev + 1) % nb; j != j_next; j = (j + 1) % nb) run.candidates.push_back(j);
  if (run.candidates.empty()) run.candidates = {j_prev, j_next};
  return run;
}

}  // namespace

std::vector<int> EvenlySpread(const std::vector<int>& indices, int limit) {
  if (static_cast<int>(indices.size()) <= limit) return indices;
  std::vector<int> out(limit);
  for (int k = 0; k < limit; ++k) out[k] = indices[k * indices.size() / limit];
  return out;
}

std::vector<bool> LongestCyclicOrderedSubset(const std::vector<int>& match, int target_size) {
  const int n = static_cast<int>(match.size());
  std::vector<bool> member(n, false);
  std::vector<int> best;
  int best_start = 0;
  std::vector<int> values(n);
  // The subset found from start q is the longest one that begins at q (q's
  // rotated value is 0, the least), so the longest over all starts is exact.
  // Starts are tried every 4th first: once the best has more than n − s
  // members (s starts tried), the optimal subset, having at least as many,
  // must contain a tried start, and the rest cannot improve on it.
  auto try_start = [&](int q) {
    if (match[q] < 0) return;
    for (int k = 0; k < n; ++k) {
      const int m = match[(q + k) % n];
      values[k] = m < 0 ? -1 : CyclicIndex(m - match[q], target_size);
    }
    std::vector<int> lis = LongestIncreasing(values);
    if (lis.size() > best.size()) {
      best = std::move(lis);
      best_start = q;
    }
  };
  constexpr int kStride = 4;
  int tried = 0;
  for (int q = 0; q < n; q += kStride, ++tried) try_start(q);
  if (static_cast<int>(best.size()) <= n - tried) {
    for (int q = 0; q < n; ++q) {
      if (q % kStride != 0) try_start(q);
      if (static_cast<int>(best.size()) == n) break;
    }
  }
  for (int k : best) member[(best_start + k) % n] = true;
  return member;
}

std::vector<int> MonotoneChoice(const std::vector<int>& outliers,
                                const std::vector<int>& candidates, const Eigen::MatrixXd& cost) {
  const int k = static_cast<int>(outliers.size()), m = static_cast<int>(candidates.size());
  std::vector<int> choice(k, -1);
  if (k == 0 || m == 0) return choice;
  const bool strict = m >= k;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // best[r][c]: min cost of outliers 0..r with outlier r at candidate c.
  Eigen::MatrixXd best = Eigen::MatrixXd::Constant(k, m, kInf);
  Eigen::MatrixXi from = Eigen::MatrixXi::Constant(k, m, -1);
  for (int c = 0; c < m; ++c) best(0, c) = cost(0, c);
  for (int r = 1; r < k; ++r) {
    double run_min = kInf;
    int run_arg = -1;
    for (int c = 0; c < m; ++c) {
      // Predecessor candidate: < c when strict, <= c otherwise.
      if (!strict && best(r - 1, c) < run_min) run_min = best(r - 1, c), run_arg = c;
      if (run_arg >= 0) {
        best(r, c) = run_min + cost(r, c);
        from(r, c) = run_arg;
      }
      if (strict && best(r - 1, c) < run_min) run_min = best(r - 1, c), run_arg = c;
    }
  }
  int c = 0;
  for (int q = 1; q < m; ++q) {
    if (best(k - 1, q) < best(k - 1, c)) c = q;
  }
  if (!std::isfinite(best(k - 1, c))) return choice;
  for (int r = k - 1; r >= 0; --r) {
    choice[r] = candidates[c];
    c = from(r, c);
    if (r > 0 && c < 0) return std::vector<int>(k, -1);
  }
  return choice;
}

OrderCorrection CorrectCyclicOrder(const Contour& a, const Contour& b,
                                   const std::vector<int>& assignment, double tps_lambda) {
  const int na = static_cast<int>(a.cols()), nb = static_cast<int>(b.cols());
  OrderCorrection out{std::vector<bool>(na, false), assignment};
  // Eq. 3.
  const std::vector<bool> inlier = LongestCyclicOrderedSubset(assignment, nb);
  std::vector<int> inliers;
  for (int i = 0; i < na; ++i) {
    out.error_match[i] = !inlier[i];
    if (inlier[i]) inliers.push_back(i);
  }
  if (inliers.size() < 3 || static_cast<int>(inliers.size()) >= na) return out;
  // Eq. 4: each run of error-matches between two inliers, against the TPS
  // of the inliers.
  const std::vector<int> control = EvenlySpread(inliers, kMaxOrderControlPoints);
  Points2 src(2, control.size()), dst(2, control.size());
  for (std::size_t k = 0; k < control.size(); ++k) {
    src.col(k) = a.col(control[k]);
    dst.col(k) = b.col(assignment[control[k]]);
  }
  const ThinPlateSpline tps(src, dst, tps_lambda);
  const int ni = static_cast<int>(inliers.size());
  for (int k = 0; k < ni; ++k) {
    const ErrorRun run = RunBetween(inliers[k], inliers[(k + 1) % ni], na, nb, assignment);
    if (run.points.empty()) continue;
    Eigen::MatrixXd run_cost(run.points.size(), run.candidates.size());
    for (std::size_t r = 0; r < run.points.size(); ++r) {
      const Eigen::Vector2d f = tps.Apply(Eigen::Vector2d(a.col(run.points[r])));
      for (std::size_t c = 0; c < run.candidates.size(); ++c) {
        run_cost(r, c) = (b.col(run.candidates[c]) - f).norm();
      }
    }
    const std::vector<int> choice = MonotoneChoice(run.points, run.candidates, run_cost);
    for (std::size_t r = 0; r < run.points.size(); ++r) {
      if (choice[r] >= 0) out.corrected[run.points[r]] = choice[r];
    }
  }
  return out;
}

}  // namespace cmotion
