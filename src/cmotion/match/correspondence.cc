#include "cmotion/match/correspondence.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/match/assignment.h"
#include "cmotion/match/crossed_limbs.h"
#include "cmotion/match/stretch_costs.h"
#include "cmotion/match/tps.h"

namespace cmotion {
namespace {

// At most `limit` of `indices`, evenly spread: TPS control points (the fit
// is cubic in their number; a smooth warp of a contour needs no more).
std::vector<int> EvenlySpread(const std::vector<int>& indices, int limit) {
  if (static_cast<int>(indices.size()) <= limit) return indices;
  std::vector<int> out(limit);
  for (int k = 0; k < limit; ++k) out[k] = indices[k * indices.size() / limit];
  return out;
}
// Eq. 4's TPS: at most this many of the inliers (25 measured as 100 to
// 0.0001 in the final accuracy, at a 64th of the solve: docs/paper-map.md).
constexpr int kMaxControlPoints = 25;
// Marks a cost not yet computed (χ² costs are >= 0 up to rounding).
constexpr double kNotComputed = -1e30;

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

// Order-preserving alignment of cycle a (na points) with a u-times denser
// sampling of cycle b (m = u nb points): each point r of a, counted from
// `start`, gets a dense position k_r, unrolled from `d_start`, with
// 0 <= k_{r+1} - k_r <= 2u. Minimizes the summed cost(i, k) (a's index, dense
// index mod m) plus `mu` ((k_{r+1} - k_r - u) / u)² per step, by dynamic
// programming; the cycle closes at k_na = m. Row r is searched only within
// `half_width` dense samples of centre[(start + r) % na] (a dense index),
// all of [0, m] when half_width >= m. Returns each point's unrolled dense
// position, or an empty vector when the band holds no path.
//
// With gap_open > 0, a step may also skip any longer stretch of b (b's
// material that a does not show, such as the inner sides of two legs that
// have parted) at gap_open + gap_extend per skipped sample of b, found in
// O(1) per cell from a running minimum over the previous row.
template <class CostFn>
std::vector<double> AlignCycles(int na, int m, const CostFn& cost, int start, int d_start, int u,
                                double mu, const std::vector<int>& centre, int half_width,
                                double gap_open = 0, double gap_extend = 0) {
  CMOTION_CHECK(na > 0 && m > 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int max_step = 2 * u;
  const std::vector<double> step_cost = StepCosts(u, mu);
  // Each row's band [lo, hi] of unrolled positions.
  std::vector<int> lo(na), hi(na);
  for (int r = 0; r < na; ++r) {
    if (half_width >= m) {
      lo[r] = 0, hi[r] = std::min(m, r * max_step);
      continue;
    }
    int c = CyclicIndex(centre[(start + r) % na] - d_start, m);
    if (r > na / 2 && c < m / 4) c += m;
    if (r < na / 2 && c > 3 * m / 4) c -= m;
    lo[r] = std::max(0, c - half_width);
    hi[r] = std::min({m, r * max_step, c + half_width});
  }
  lo[0] = hi[0] = 0;
  int width = 1;
  for (int r = 0; r < na; ++r) width = std::max(width, hi[r] - lo[r] + 1);
  std::vector<double> d(static_cast<std::size_t>(na) * width, kInf);
  std::vector<std::int32_t> back(static_cast<std::size_t>(na) * width, 0);
  auto at = [&](int r, int k) { return static_cast<std::size_t>(r) * width + (k - lo[r]); };
  const bool gaps = gap_open > 0;
  const double extend = gap_extend / u;  // per dense position
  // The cheapest gap from row r into positions k taken in increasing order:
  // a running minimum of d(r, k') − extend k' over k' <= k − max_step − 1,
  // folded in as k advances.
  struct GapFrom {
    double run = kInf;
    int arg = -1, next = 0;
  };
  auto gap_into = [&](int r, int k, GapFrom* g) {
    const int last = std::min(hi[r], k - max_step - 1);
    for (; g->next <= last; ++g->next) {
      const double v = d[at(r, g->next)] - extend * g->next;
      if (v < g->run) g->run = v, g->arg = g->next;
    }
    return g->arg < 0 ? kInf : g->run + gap_open + extend * k;
  };
  d[at(0, 0)] = cost(start, d_start);
  for (int r = 1; r < na; ++r) {
    const int i = (start + r) % na;
    GapFrom from_previous{kInf, -1, lo[r - 1]};
    for (int k = lo[r]; k <= hi[r]; ++k) {
      double best = kInf;
      int arg = -1;
      const int st_lo = std::max(0, k - hi[r - 1]), st_hi = std::min(max_step, k - lo[r - 1]);
      for (int st = st_lo; st <= st_hi; ++st) {
        const double v = d[at(r - 1, k - st)] + step_cost[st];
        if (v < best) best = v, arg = st;
      }
      if (gaps) {
        const double v = gap_into(r - 1, k, &from_previous);
        if (v < best) best = v, arg = k - from_previous.arg;
      }
      if (arg < 0 || best == kInf) continue;
      d[at(r, k)] = best + cost(i, (d_start + k) % m);
      back[at(r, k)] = arg;
    }
  }
  double best = kInf;
  int k = -1;
  for (int st = 0; st <= max_step && st <= m; ++st) {
    const int kk = m - st;
    if (kk < lo[na - 1] || kk > hi[na - 1]) continue;
    const double v = d[at(na - 1, kk)] + step_cost[st];
    if (v < best) best = v, k = kk;
  }
  if (gaps) {
    GapFrom from_last{kInf, -1, lo[na - 1]};
    const double v = gap_into(na - 1, m, &from_last);
    if (v < best) best = v, k = from_last.arg;
  }
  if (k < 0) return {};
  std::vector<double> out(na);
  for (int r = na - 1; r >= 0; --r) {
    out[(start + r) % na] = d_start + k;
    if (r > 0) k -= back[at(r, k)];
  }
  return out;
}

}  // namespace

void CorrespondenceOptions::Check() const {
  shape_context.Check();
  CMOTION_CHECK(tps_lambda >= 0) << "CorrespondenceOptions.tps_lambda";
  CMOTION_CHECK(stretch_penalty >= 0) << "CorrespondenceOptions.stretch_penalty";
  CMOTION_CHECK(gap_open >= 0 && gap_extend >= 0) << "CorrespondenceOptions.gap_open / gap_extend";
  CMOTION_CHECK(turning_weight >= 0) << "CorrespondenceOptions.turning_weight";
  CMOTION_CHECK(appearance_weight >= 0) << "CorrespondenceOptions.appearance_weight";
  CMOTION_CHECK(density >= 1 && density <= 16) << "CorrespondenceOptions.density";
  CMOTION_CHECK(band >= 0) << "CorrespondenceOptions.band";
  CMOTION_CHECK(smoothing >= 0) << "CorrespondenceOptions.smoothing";
  CMOTION_CHECK(refine_control_points >= 3 && refine_lambda >= 0)
      << "CorrespondenceOptions.refine_control_points / refine_lambda";
  CMOTION_CHECK(limbs.candidates >= 0 && limbs.split_reach >= 0 && limbs.row_reach >= 0 &&
                limbs.context_weight >= 0 && limbs.skip_top >= 0 && limbs.skip_top < 1)
      << "CorrespondenceOptions.limbs";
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

namespace {

// Correspond, or, with `prior` (an index into b per point of a), the final
// stage alone around it.
Correspondence CorrespondImpl(const DescribedContour& da, const DescribedContour& db,
                              const CorrespondenceOptions& options, const std::vector<int>* prior) {
  options.Check();
  const Contour& a = da.points;
  const Contour& b = db.points;
  const Eigen::MatrixXd& ha = da.histograms;
  const Eigen::MatrixXd& hb = db.histograms;
  const int na = static_cast<int>(a.cols()), nb = static_cast<int>(b.cols());
  CMOTION_CHECK(na >= 8 && nb >= 8) << "contours need at least 8 points";
  CMOTION_CHECK(ha.rows() == na && hb.rows() == nb && ha.cols() == options.shape_context.bins() &&
                hb.cols() == ha.cols())
      << "contours described with other shape-context options";
  Correspondence result;

  const bool use_appearance =
      options.appearance_weight > 0 && da.appearance.size() > 0 && db.appearance.size() > 0;
  if (use_appearance) {
    CMOTION_CHECK(da.appearance.rows() == na && db.appearance.rows() == nb &&
                  da.appearance.cols() == db.appearance.cols())
        << "contours described with other appearance sizes";
  }
  // Eq. 1–2.
  const Eigen::MatrixXd cost = ChiSquaredCosts(ha, hb);
  if (prior != nullptr) {
    CMOTION_CHECK_EQ(static_cast<int>(prior->size()), na);
    result.assignment = *prior;
  } else {
    result.assignment = SolveAssignment(cost, 1.0).row_to_col;
  }
  result.corrected = result.assignment;
  result.error_match.assign(na, false);
  result.swapped.assign(na, false);

  if (options.correct_order && prior == nullptr) {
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
  // Shape-context cost of a's point i against dense position k. Dense
  // positions k = u j are b's samples (cost(i, j)); the others get their own
  // histograms, or, with interpolate_costs, costs linear between samples.
  Contour dense(2, m);
  for (int k = 0; k < m; ++k) dense.col(k) = PointAtArc(b, arc_b, perimeter * k / m);
  // Between-sample costs, na by (u - 1) nb (dense k = u j + f is column
  // j (u - 1) + f - 1), computed when the alignment asks for them (its band
  // needs a tenth of them; see cell_cost below).
  std::optional<ChiSquaredPairs> between_chi;
  if (!options.interpolate_costs && u > 1) {
    // Tangents over the same arc length as at b's samples.
    const Points2 dense_tangent = ChordTangents(dense, options.shape_context.tangent_span * u);
    Points2 between(2, (u - 1) * nb), between_tangent(2, (u - 1) * nb);
    for (int j = 0; j < nb; ++j) {
      for (int f = 1; f < u; ++f) {
        const int k = u * j + f, c = j * (u - 1) + f - 1;
        between.col(c) = dense.col(k);
        between_tangent.col(c) = dense_tangent.col(k);
      }
    }
    between_chi.emplace(ha, ShapeContextsAt(between, between_tangent, b, options.shape_context));
  }
  // Local turning angles of a's points and of the dense positions, at the
  // same arc spans.
  constexpr int kTurnScales = 3;
  TurningMatrix turn_a, turn_b;
  if (options.turning_weight > 0) {
    turn_a = TurningAngles(a, 1, kTurnScales);
    turn_b = TurningAngles(dense, u, kTurnScales);
  }
  auto turning = [&](int i, int k) {
    const double* ta = turn_a.data() + static_cast<std::ptrdiff_t>(i) * kTurnScales;
    const double* tb = turn_b.data() + static_cast<std::ptrdiff_t>(k) * kTurnScales;
    double sum = 0;
    for (int s = 0; s < kTurnScales; ++s) {
      // Turns of ±π (a cusp) are the same turn: differences wrap to ±π.
      double d = ta[s] - tb[s];
      d = d > std::numbers::pi ? d - 2 * std::numbers::pi : d;
      d = d < -std::numbers::pi ? d + 2 * std::numbers::pi : d;
      sum += d * d;
    }
    return options.turning_weight * sum;
  };
  auto sc_only = [&](int i, int k) {
    const int j = k / u, f = k - j * u;
    if (f == 0) return cost(i, j);
    if (!options.interpolate_costs) return (*between_chi)(i, j * (u - 1) + f - 1);
    const double w = static_cast<double>(f) / u;
    return (1 - w) * cost(i, j) + w * cost(i, (j + 1) % nb);
  };
  // Colours at the dense positions, linear between b's samples (rows of a
  // row-major matrix, so that each cost reads two contiguous rows).
  ColourRows colour_a, colour_b;
  if (use_appearance) {
    colour_a = da.appearance;
    colour_b.resize(m, db.appearance.cols());
    for (int k = 0; k < m; ++k) {
      const int j = k / u;
      const double w = static_cast<double>(k - j * u) / u;
      colour_b.row(k) =
          (1 - w) * db.appearance.row(j) + w * db.appearance.row(CyclicIndex(j + 1, nb));
    }
  }
  const int features = static_cast<int>(colour_b.cols());
  auto appearance = [&](int i, int k) {
    const double* fa = colour_a.data() + static_cast<std::ptrdiff_t>(i) * features;
    const double* fb = colour_b.data() + static_cast<std::ptrdiff_t>(k) * features;
    double sum = 0;
    for (int f = 0; f < features; ++f) sum += (fa[f] - fb[f]) * (fa[f] - fb[f]);
    return options.appearance_weight * sum;
  };
  // Each cell's cost is computed once: the two passes of a round, and the
  // refinement round after them, read mostly the same cells. Kept for the
  // first round's band (row i: the cache_width dense positions from
  // cache_lo[i], cyclic); cells outside it are computed each time.
  auto cell = [&](int i, int k) {
    double c = options.turning_weight > 0 ? sc_only(i, k) + turning(i, k) : sc_only(i, k);
    if (use_appearance) c += appearance(i, k);
    return c;
  };
  std::vector<double> cell_cost;
  std::vector<int> cache_lo;
  int cache_width = 0;
  auto sc_cost = [&](int i, int k) {
    const int offset = CyclicIndex(k - cache_lo[i], m);
    if (offset >= cache_width) return cell(i, k);
    double& c = cell_cost[static_cast<std::size_t>(i) * cache_width + offset];
    if (c == kNotComputed) c = cell(i, k);
    return c;
  };
  // Dense position of a's point i, from the corrected match of the nearest
  // consistent point.
  auto anchor = [&](int i) {
    for (int r = 0; r < na; ++r) {
      for (int q : {i + r, i - r}) {
        const int s2 = CyclicIndex(q, na);
        if (!result.error_match[s2] && result.corrected[s2] >= 0) {
          const double pos =
              arc_b(result.corrected[s2]) / perimeter * m - static_cast<double>(q - i) * m / na;
          return CyclicIndex(static_cast<int>(std::lround(pos)), m);
        }
      }
    }
    return CyclicIndex(static_cast<int>(std::lround(static_cast<double>(i) * m / na)), m);
  };
  // The band's centre: π' (order-preserving), in dense positions.
  std::vector<int> centre(na);
  for (int i = 0; i < na; ++i) {
    centre[i] =
        result.corrected[i] >= 0
            ? CyclicIndex(static_cast<int>(std::lround(arc_b(result.corrected[i]) / perimeter * m)),
                          m)
            : anchor(i);
  }
  const int half_width = options.band > 0 ? options.band * u : m;
  cache_width = std::min(m, 2 * half_width + 1);
  cache_lo.resize(na);
  for (int i = 0; i < na; ++i) cache_lo[i] = cache_width == m ? 0 : centre[i] - half_width;
  cell_cost.assign(static_cast<std::size_t>(na) * cache_width, kNotComputed);
  const int half = na / 2;
  std::vector<double> pos(na);
  // One pass from a's point `start`, within the band or, when the band
  // holds no path, over the whole contour.
  auto pass = [&](const auto& c, int start, int anchor_pos) {
    std::vector<double> p = AlignCycles(na, m, c, start, anchor_pos, u, options.stretch_penalty,
                                        centre, half_width, options.gap_open, options.gap_extend);
    if (p.empty()) {
      p = AlignCycles(na, m, c, start, anchor_pos, u, options.stretch_penalty, centre, m,
                      options.gap_open, options.gap_extend);
    }
    return p;
  };
  // The first round: two passes, each half of a taken from the pass that
  // started farther from it.
  {
    const std::vector<double> first = pass(sc_cost, 0, anchor(0)),
                              second = pass(sc_cost, half, anchor(half));
    CMOTION_CHECK(!first.empty() && !second.empty()) << "alignment found no path";
    for (int i = 0; i < na; ++i) {
      const bool near_first_start = i < na / 4 || i >= na - na / 4;
      pos[i] = near_first_start ? second[i] : first[i];
    }
  }
  // Crossed limbs (frames of one video): two of a's limbs found the other
  // way round on b, which the order-preserving alignment cannot follow.
  if (use_appearance && options.swap_limbs) {
    auto local = [&](int i, int k) {
      double c = options.limbs.context_weight * sc_only(i, k) + appearance(i, k);
      if (options.turning_weight > 0) c += turning(i, k);
      return c;
    };
    const StretchCosts costs{options.stretch_penalty, options.gap_open, options.gap_extend,
                             half_width};
    for (int i : SwapCrossedLimbs(a, b, u, colour_a, colour_b, local, options.limbs, costs, &pos)) {
      result.swapped[i] = true;
    }
  }
  const double spacing = perimeter / nb;
  const int rounds =
      use_appearance && !options.refine_with_appearance ? 0 : options.refine_iterations;
  for (int round = 0; round < rounds; ++round) {
    std::vector<int> all(na);
    for (int i = 0; i < na; ++i) all[i] = i;
    const std::vector<int> control = EvenlySpread(all, options.refine_control_points);
    Points2 src(2, control.size()), matched(2, control.size());
    for (std::size_t k = 0; k < control.size(); ++k) {
      src.col(k) = a.col(control[k]);
      matched.col(k) = PointAtArc(b, arc_b, pos[control[k]] / m * perimeter);
    }
    const ThinPlateSpline warp(src, matched, options.refine_lambda);
    const Points2 warped = warp.Apply(a);
    const double g = options.geometric_weight / (spacing * spacing);
    auto combined = [&](int i, int k) {
      return sc_cost(i, k) + g * (warped.col(i) - dense.col(k)).squaredNorm();
    };
    for (int i = 0; i < na; ++i) centre[i] = CyclicIndex(static_cast<int>(std::lround(pos[i])), m);
    // One pass, from a's point 0 anchored where the last round put it (the
    // first round took point 0 from its pass started half a cycle away):
    // a second pass measured the same to 0.2 points (docs/paper-map.md).
    pos = pass(combined, 0, centre[0]);
    CMOTION_CHECK(!pos.empty()) << "alignment found no path";
  }
  // Unwrap to a non-decreasing sequence, smooth cyclically, wrap back.
  for (int i = 1; i < na; ++i) {
    while (pos[i] < pos[i - 1] - 0.5 * m) pos[i] += m;
    while (pos[i] > pos[i - 1] + 0.5 * m) pos[i] -= m;
  }
  if (options.smoothing > 0) {
    const int radius = std::max(1, static_cast<int>(std::ceil(3 * options.smoothing)));
    std::vector<double> smooth(na);
    // The unrolled position of point q (any integer), and whether the step
    // from q to q + 1 is a gap (or a seam of the two passes as long) or
    // steps back (the ends of two limbs matched swapped), which the
    // smoothing does not cross.
    auto unrolled = [&](int q) {
      return pos[CyclicIndex(q, na)] + std::floor(static_cast<double>(q) / na) * m;
    };
    auto gap_after = [&](int q) {
      const double step = unrolled(q + 1) - unrolled(q);
      return step > 2 * u + 0.5 || step < -0.5;
    };
    std::vector<double> weight(radius + 1);
    for (int r = 0; r <= radius; ++r) {
      weight[r] = std::exp(-0.5 * r * r / (options.smoothing * options.smoothing));
    }
    for (int i = 0; i < na; ++i) {
      double acc = 0, wsum = 0;
      for (int dir : {-1, 1}) {
        for (int r = dir > 0 ? 1 : 0; r <= radius; ++r) {
          const int q = i + dir * r;
          if (r > 0 && gap_after(dir > 0 ? q - 1 : q)) break;
          acc += weight[r] * unrolled(q);
          wsum += weight[r];
        }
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

}  // namespace

TurningMatrix TurningAngles(const Contour& points, int unit, int scales) {
  CMOTION_CHECK(unit >= 1 && scales >= 1);
  const int n = static_cast<int>(points.cols());
  TurningMatrix turn(n, scales);
  for (int s = 0; s < scales; ++s) {
    const int span = unit << s;
    // The chords join points smoothed over half the span, so that boundary
    // noise at the chords' ends does not turn them.
    const Contour q = SmoothClosed(points, 0.5 * span);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d in = q.col(i) - q.col(CyclicIndex(i - span, n));
      const Eigen::Vector2d out = q.col(CyclicIndex(i + span, n)) - q.col(i);
      turn(i, s) = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    }
  }
  return turn;
}

DescribedContour Describe(const Contour& points, const CorrespondenceOptions& options) {
  return {points, ShapeContexts(points, options.shape_context), {}};
}

Eigen::MatrixXd ContourAppearance(const Contour& points, const cv::Mat& image,
                                  const std::vector<double>& depths, double smoothing) {
  CMOTION_CHECK(image.type() == CV_8UC3 || image.type() == CV_8UC4) << "appearance image type";
  CMOTION_CHECK_GE(smoothing, 0) << "appearance smoothing";
  const Contour smoothed = SmoothClosed(points, smoothing);
  const int n = static_cast<int>(smoothed.cols());
  const int channels = image.channels();
  CMOTION_CHECK_GE(n, 3);
  // Inward: (−t_y, t_x) for a polygon of positive signed area.
  const double sign = SignedArea2(smoothed) > 0 ? 1.0 : -1.0;
  const Points2 chords = ChordTangents(smoothed, 2);
  Eigen::MatrixXd out(n, 3 * static_cast<Eigen::Index>(depths.size()));
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d t = chords.col(i);
    const double len = t.norm();
    t = len > 0 ? Eigen::Vector2d(t / len) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d inward = sign * Eigen::Vector2d(-t.y(), t.x());
    for (std::size_t d = 0; d < depths.size(); ++d) {
      const Eigen::Vector2d p = smoothed.col(i) + depths[d] * inward;
      const double x = std::clamp(p.x(), 0.0, image.cols - 1.001),
                   y = std::clamp(p.y(), 0.0, image.rows - 1.001);
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      const double fx = x - x0, fy = y - y0;
      const uchar* row0 = image.ptr<uchar>(y0) + x0 * channels;
      const uchar* row1 = image.ptr<uchar>(y0 + 1) + x0 * channels;
      for (int c = 0; c < 3; ++c) {
        const double v = (1 - fy) * ((1 - fx) * row0[c] + fx * row0[channels + c]) +
                         fy * ((1 - fx) * row1[c] + fx * row1[channels + c]);
        out(i, 3 * static_cast<Eigen::Index>(d) + c) = v / 255.0;
      }
    }
  }
  return out;
}

Correspondence Correspond(const DescribedContour& a, const DescribedContour& b,
                          const CorrespondenceOptions& options) {
  return CorrespondImpl(a, b, options, nullptr);
}

Correspondence Correspond(const Contour& a, const Contour& b,
                          const CorrespondenceOptions& options) {
  return Correspond(Describe(a, options), Describe(b, options), options);
}

Correspondence CorrespondNear(const DescribedContour& a, const DescribedContour& b,
                              const std::vector<int>& prior, const CorrespondenceOptions& options) {
  for (int j : prior) CMOTION_CHECK(j >= 0 && j < b.points.cols()) << "prior index out of range";
  return CorrespondImpl(a, b, options, &prior);
}

Correspondence CorrespondNear(const Contour& a, const Contour& b, const std::vector<int>& prior,
                              const CorrespondenceOptions& options) {
  return CorrespondNear(Describe(a, options), Describe(b, options), prior, options);
}

}  // namespace cmotion
