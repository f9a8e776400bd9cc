// The final stage's order-preserving alignment of two closed contours
// (match/correspondence.cc): each point of cycle a (n_a points) gets a
// position on a u-times denser sampling of cycle b (m = u n_b positions),
// in order, by dynamic programming within a band, with steps that stretch
// and gaps that skip material of b that a does not show.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "cmotion/match/stretch_costs.h"

namespace cmotion {

/// The alignment's table and costs. Row r is a's point (start + r) % n_a,
/// column k its unrolled dense position d_start + k, searched within
/// [lo[r], hi[r]]; `d` the least cost of a path to (r, k), `back` the step
/// taken into it.
struct CycleAlignment {
  int na = 0, m = 0, start = 0, d_start = 0, max_step = 0;
  std::vector<double> step_cost;
  bool gaps = false;
  double gap_open = 0, extend = 0;  // extend: per dense position
  std::vector<int> lo, hi;
  int width = 1;
  std::vector<double> d;
  std::vector<std::int32_t> back;

  std::size_t at(int r, int k) const { return static_cast<std::size_t>(r) * width + (k - lo[r]); }

  /// The cheapest gap from row r into positions k taken in increasing
  /// order: a running minimum of d(r, k') − extend k' over
  /// k' <= k − max_step − 1, folded in as k advances.
  struct GapFrom {
    double run = std::numeric_limits<double>::infinity();
    int arg = -1, next = 0;
  };
  double GapInto(int r, int k, GapFrom* g) const {
    const int last = std::min(hi[r], k - max_step - 1);
    for (; g->next <= last; ++g->next) {
      const double v = d[at(r, g->next)] - extend * g->next;
      if (v < g->run) g->run = v, g->arg = g->next;
    }
    return g->arg < 0 ? std::numeric_limits<double>::infinity() : g->run + gap_open + extend * k;
  }
};

/// The empty table of an alignment from a's point `start` anchored at dense
/// position `d_start`, steps of 0..2u at `mu` ((step − u) / u)², row r's band
/// within `half_width` of centre[(start + r) % n_a] (all of [0, m] when
/// half_width >= m), gaps at gap_open + gap_extend per skipped sample of b
/// (none when gap_open is 0).
CycleAlignment StartCycleAlignment(int na, int m, int start, int d_start, int u, double mu,
                                   const std::vector<int>& centre, int half_width, double gap_open,
                                   double gap_extend);

/// Fills the table row by row on cost(i, k) (a's index, dense index mod m).
template <class CostFn>
void FillCycleAlignment(CycleAlignment& t, const CostFn& cost) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  t.d[t.at(0, 0)] = cost(t.start, t.d_start);
  for (int r = 1; r < t.na; ++r) {
    const int i = (t.start + r) % t.na;
    CycleAlignment::GapFrom from_previous{kInf, -1, t.lo[r - 1]};
    for (int k = t.lo[r]; k <= t.hi[r]; ++k) {
      double best = kInf;
      int arg = -1;
      const int st_lo = std::max(0, k - t.hi[r - 1]), st_hi = std::min(t.max_step, k - t.lo[r - 1]);
      for (int st = st_lo; st <= st_hi; ++st) {
        const double v = t.d[t.at(r - 1, k - st)] + t.step_cost[st];
        if (v < best) best = v, arg = st;
      }
      if (t.gaps) {
        const double v = t.GapInto(r - 1, k, &from_previous);
        if (v < best) best = v, arg = k - from_previous.arg;
      }
      if (arg < 0 || best == kInf) continue;
      t.d[t.at(r, k)] = best + cost(i, (t.d_start + k) % t.m);
      t.back[t.at(r, k)] = arg;
    }
  }
}

/// The filled table's path, closed at k = m: each point's unrolled dense
/// position (in a's order), or an empty vector when the band holds no path.
std::vector<double> TraceCycleAlignment(const CycleAlignment& t);

/// Order-preserving alignment of cycle a (na points) with a u-times denser
/// sampling of cycle b (m = u nb points): each point r of a, counted from
/// `start`, gets a dense position k_r, unrolled from `d_start`, with
/// 0 <= k_{r+1} - k_r <= 2u. Minimizes the summed cost(i, k) (a's index, dense
/// index mod m) plus `mu` ((k_{r+1} - k_r - u) / u)² per step; the cycle
/// closes at k_na = m. Row r is searched only within `half_width` dense
/// samples of centre[(start + r) % na] (a dense index), all of [0, m] when
/// half_width >= m. Returns each point's unrolled dense position, or an
/// empty vector when the band holds no path.
///
/// With gap_open > 0, a step may also skip any longer stretch of b (b's
/// material that a does not show, such as the inner sides of two legs that
/// have parted) at gap_open + gap_extend per skipped sample of b, found in
/// O(1) per cell from a running minimum over the previous row.
template <class CostFn>
std::vector<double> AlignCycles(int na, int m, const CostFn& cost, int start, int d_start, int u,
                                double mu, const std::vector<int>& centre, int half_width,
                                double gap_open = 0, double gap_extend = 0) {
  CycleAlignment t =
      StartCycleAlignment(na, m, start, d_start, u, mu, centre, half_width, gap_open, gap_extend);
  FillCycleAlignment(t, cost);
  return TraceCycleAlignment(t);
}

}  // namespace cmotion
