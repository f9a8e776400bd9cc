#include "cmotion/match/correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/match/assignment.h"
#include "cmotion/match/tps.h"

namespace cmotion {
namespace {

int Mod(int a, int n) { return ((a % n) + n) % n; }

// At most `limit` of `indices`, evenly spread: TPS control points (the fit
// is cubic in their number; a smooth warp of a contour needs no more).
std::vector<int> EvenlySpread(const std::vector<int>& indices, int limit) {
  if (static_cast<int>(indices.size()) <= limit) return indices;
  std::vector<int> out(limit);
  for (int k = 0; k < limit; ++k) out[k] = indices[k * indices.size() / limit];
  return out;
}
constexpr int kMaxControlPoints = 100;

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

// Picks, for the outliers `outliers` (in order) strictly increasing
// candidates among `candidates` (in cyclic order) minimizing the summed cost
// cost(o, c); when there are fewer candidates than outliers, candidates may
// repeat (non-decreasing). Dynamic programming, O(k m).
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

// Order-preserving alignment of cycle a (rows of `cost`, na points) with a
// u-times denser sampling of cycle b (columns, m = u nb points): each point
// r of a, counted from `start`, gets a dense position k_r, unrolled from
// `d_start`, with 0 <= k_{r+1} - k_r <= 2u. Minimizes the summed cost plus
// `mu` ((k_{r+1} - k_r - u) / u)² per step, by dynamic programming; the
// cycle closes at k_na = m. Returns each point's unrolled dense position.
std::vector<double> AlignCycles(const Eigen::MatrixXd& cost, int start, int d_start, int u,
                                double mu) {
  const int na = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int max_step = 2 * u;
  std::vector<double> step_cost(max_step + 1);
  for (int st = 0; st <= max_step; ++st) {
    const double x = static_cast<double>(st - u) / u;
    step_cost[st] = mu * x * x;
  }
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(na, m + 1, kInf);
  Eigen::Matrix<signed char, Eigen::Dynamic, Eigen::Dynamic> back(na, m + 1);
  CMOTION_CHECK(na > 0 && m > 0);
  auto c = [&](int r, int k) { return cost((start + r) % na, (d_start + k) % m); };
  d(0, 0) = c(0, 0);
  for (int r = 1; r < na; ++r) {
    const int k_max = std::min(m, r * max_step);
    for (int k = 0; k <= k_max; ++k) {
      double best = kInf;
      int arg = -1;
      for (int st = 0; st <= max_step && st <= k; ++st) {
        const double v = d(r - 1, k - st) + step_cost[st];
        if (v < best) best = v, arg = st;
      }
      if (arg < 0) continue;
      d(r, k) = best + c(r, k);
      back(r, k) = static_cast<signed char>(arg);
    }
  }
  double best = kInf;
  int k = -1;
  for (int st = 0; st <= max_step && st <= m; ++st) {
    const double v = d(na - 1, m - st) + step_cost[st];
    if (v < best) best = v, k = m - st;
  }
  CMOTION_CHECK(k >= 0) << "alignment found no path";
  std::vector<double> out(na);
  for (int r = na - 1; r >= 0; --r) {
    out[(start + r) % na] = d_start + k;
    if (r > 0) k -= back(r, k);
  }
  return out;
}

}  // namespace

void CorrespondenceOptions::Check() const {
  shape_context.Check();
  CMOTION_CHECK(tps_lambda >= 0) << "CorrespondenceOptions.tps_lambda";
  CMOTION_CHECK(stretch_penalty >= 0) << "CorrespondenceOptions.stretch_penalty";
  CMOTION_CHECK(density >= 1 && density <= 16) << "CorrespondenceOptions.density";
  CMOTION_CHECK(smoothing >= 0) << "CorrespondenceOptions.smoothing";
}

std::vector<bool> LongestCyclicOrderedSubset(const std::vector<int>& match, int target_size) {
  const int n = static_cast<int>(match.size());
  std::vector<bool> member(n, false);
  std::vector<int> best;
  int best_start = 0;
  std::vector<int> values(n);
  for (int q = 0; q < n; ++q) {
    if (match[q] < 0) continue;
    // Rotate a to start at q and b to start at match[q].
    for (int k = 0; k < n; ++k) {
      const int m = match[(q + k) % n];
      values[k] = m < 0 ? -1 : Mod(m - match[q], target_size);
    }
    std::vector<int> lis = LongestIncreasing(values);
    if (lis.size() > best.size()) {
      best = std::move(lis);
      best_start = q;
    }
    if (static_cast<int>(best.size()) == n) break;
  }
  for (int k : best) member[(best_start + k) % n] = true;
  return member;
}

Correspondence Correspond(const Contour& a, const Contour& b,
                          const CorrespondenceOptions& options) {
  options.Check();
  const int na = static_cast<int>(a.cols()), nb = static_cast<int>(b.cols());
  CMOTION_CHECK(na >= 8 && nb >= 8) << "contours need at least 8 points";
  Correspondence result;

  // Eq. 1–2.
  const Eigen::MatrixXd ha = ShapeContexts(a, options.shape_context);
  const Eigen::MatrixXd hb = ShapeContexts(b, options.shape_context);
  const Eigen::MatrixXd cost = ChiSquaredCosts(ha, hb);
  result.assignment = SolveAssignment(cost, 1.0).row_to_col;
  result.corrected = result.assignment;
  result.error_match.assign(na, false);

  if (options.correct_order) {
    // Eq. 3.
    const std::vector<bool> inlier = LongestCyclicOrderedSubset(result.assignment, nb);
    std::vector<int> inliers;
    for (int i = 0; i < na; ++i) {
      result.error_match[i] = !inlier[i];
      if (inlier[i]) inliers.push_back(i);
    }
    // Eq. 4: re-estimate each run of error-matches between two inliers,
    // inside the gap their matches leave on b, against the TPS of the
    // inliers, keeping the cyclic order.
    if (inliers.size() >= 3 && static_cast<int>(inliers.size()) < na) {
      const std::vector<int> control = EvenlySpread(inliers, kMaxControlPoints);
      Points2 src(2, control.size()), dst(2, control.size());
      for (std::size_t k = 0; k < control.size(); ++k) {
        src.col(k) = a.col(control[k]);
        dst.col(k) = b.col(result.assignment[control[k]]);
      }
      const ThinPlateSpline tps(src, dst, options.tps_lambda);
      const int ni = static_cast<int>(inliers.size());
      for (int k = 0; k < ni; ++k) {
        const int i_prev = inliers[k], i_next = inliers[(k + 1) % ni];
        std::vector<int> run;
        for (int i = (i_prev + 1) % na; i != i_next; i = (i + 1) % na) run.push_back(i);
        if (run.empty()) continue;
        const int j_prev = result.assignment[i_prev], j_next = result.assignment[i_next];
        std::vector<int> candidates;
        for (int j = (j_prev + 1) % nb; j != j_next; j = (j + 1) % nb) candidates.push_back(j);
        if (candidates.empty()) candidates = {j_prev, j_next};
        Eigen::MatrixXd run_cost(run.size(), candidates.size());
        for (std::size_t r = 0; r < run.size(); ++r) {
          const Eigen::Vector2d f = tps.Apply(Eigen::Vector2d(a.col(run[r])));
          for (std::size_t c = 0; c < candidates.size(); ++c) {
            run_cost(r, c) = (b.col(candidates[c]) - f).norm();
          }
        }
        const std::vector<int> choice = MonotoneChoice(run, candidates, run_cost);
        for (std::size_t r = 0; r < run.size(); ++r) {
          if (choice[r] >= 0) result.corrected[run[r]] = choice[r];
        }
      }
    }
  }

  // Final stage: order-preserving alignment against a denser sampling of
  // b, from two starts half a cycle apart so that neither start's anchoring
  // matters; each half of a is taken from the pass that started farthest
  // from it. Then optional refinement rounds with a geometric term.
  result.target_arc.resize(na);
  result.target_points.resize(2, na);
  const Eigen::VectorXd arc_b = ArcLengths(b);
  const double perimeter = Perimeter(b);
  if (!options.subsample) {
    for (int i = 0; i < na; ++i) {
      const int j = result.corrected[i];
      result.target_arc(i) = j >= 0 ? arc_b(j) : std::numeric_limits<double>::quiet_NaN();
      result.target_points.col(i) =
          j >= 0 ? Eigen::Vector2d(b.col(j)) : Eigen::Vector2d::Constant(std::nan(""));
    }
    return result;
  }
  const int u = options.density;
  const int m = u * nb;
  Contour dense(2, m);
  Points2 dense_tangent(2, m);
  for (int k = 0; k < m; ++k) dense.col(k) = PointAtArc(b, arc_b, perimeter * k / m);
  for (int k = 0; k < m; ++k)
    dense_tangent.col(k) = dense.col((k + 1) % m) - dense.col((k + m - 1) % m);
  const Eigen::MatrixXd dense_cost =
      ChiSquaredCosts(ha, ShapeContextsAt(dense, dense_tangent, b, options.shape_context));
  // Dense position of a's point i, from the corrected match of the nearest
  // consistent point.
  auto anchor = [&](int i) {
    for (int r = 0; r < na; ++r) {
      for (int q : {i + r, i - r}) {
        const int s2 = Mod(q, na);
        if (!result.error_match[s2] && result.corrected[s2] >= 0) {
          const double pos =
              arc_b(result.corrected[s2]) / perimeter * m - static_cast<double>(q - i) * m / na;
          return Mod(static_cast<int>(std::lround(pos)), m);
        }
      }
    }
    return Mod(static_cast<int>(std::lround(static_cast<double>(i) * m / na)), m);
  };
  const int half = na / 2;
  std::vector<double> pos(na);
  auto align = [&](const Eigen::MatrixXd& c, int anchor0, int anchor_half) {
    const std::vector<double> first = AlignCycles(c, 0, anchor0, u, options.stretch_penalty);
    const std::vector<double> second =
        AlignCycles(c, half, anchor_half, u, options.stretch_penalty);
    for (int i = 0; i < na; ++i) {
      const bool near_first_start = i < na / 4 || i >= na - na / 4;
      pos[i] = near_first_start ? second[i] : first[i];
    }
  };
  align(dense_cost, anchor(0), anchor(half));
  const double spacing = perimeter / nb;
  for (int round = 0; round < options.refine_iterations; ++round) {
    std::vector<int> all(na);
    for (int i = 0; i < na; ++i) all[i] = i;
    const std::vector<int> control = EvenlySpread(all, kMaxControlPoints);
    Points2 src(2, control.size()), matched(2, control.size());
    for (std::size_t k = 0; k < control.size(); ++k) {
      src.col(k) = a.col(control[k]);
      matched.col(k) = PointAtArc(b, arc_b, pos[control[k]] / m * perimeter);
    }
    const ThinPlateSpline warp(src, matched, options.refine_lambda);
    const Points2 warped = warp.Apply(a);
    Eigen::MatrixXd combined = dense_cost;
    for (int i = 0; i < na; ++i) {
      for (int k = 0; k < m; ++k) {
        combined(i, k) += options.geometric_weight * (warped.col(i) - dense.col(k)).squaredNorm() /
                          (spacing * spacing);
      }
    }
    align(combined, Mod(static_cast<int>(std::lround(pos[0])), m),
          Mod(static_cast<int>(std::lround(pos[half])), m));
  }
  // Unwrap to a non-decreasing sequence, smooth cyclically, wrap back.
  for (int i = 1; i < na; ++i) {
    while (pos[i] < pos[i - 1] - 0.5 * m) pos[i] += m;
    while (pos[i] > pos[i - 1] + 0.5 * m) pos[i] -= m;
  }
  if (options.smoothing > 0) {
    const int radius = std::max(1, static_cast<int>(std::ceil(3 * options.smoothing)));
    std::vector<double> smooth(na);
    for (int i = 0; i < na; ++i) {
      double acc = 0, wsum = 0;
      for (int r = -radius; r <= radius; ++r) {
        const int q = i + r;
        const double turns = std::floor(static_cast<double>(q) / na);
        const double w = std::exp(-0.5 * r * r / (options.smoothing * options.smoothing));
        acc += w * (pos[Mod(q, na)] + turns * m);
        wsum += w;
      }
      smooth[i] = acc / wsum;
    }
    pos = smooth;
  }
  for (int i = 0; i < na; ++i) {
    double sarc = std::fmod(pos[i] / m * perimeter, perimeter);
    if (sarc < 0) sarc += perimeter;
    result.target_arc(i) = sarc;
    result.target_points.col(i) = PointAtArc(b, arc_b, sarc);
  }
  return result;
}

}  // namespace cmotion
