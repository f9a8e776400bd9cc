#include "cmotion/match/cycle_alignment.h"

#include <algorithm>

#include "cmotion/core/check.h"
#include "cmotion/core/types.h"

namespace cmotion {

CycleAlignment StartCycleAlignment(int na, int m, int start, int d_start, int u, double mu,
                                   const std::vector<int>& centre, int half_width, double gap_open,
                                   double gap_extend) {
  CMOTION_CHECK(na > 0 && m > 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  CycleAlignment t;
  t.na = na, t.m = m, t.start = start, t.d_start = d_start, t.max_step = 2 * u;
  t.step_cost = StepCosts(u, mu);
  t.gaps = gap_open > 0;
  t.gap_open = gap_open;
  t.extend = gap_extend / u;
  // Each row's band [lo, hi] of unrolled positions.
  t.lo.resize(na), t.hi.resize(na);
  for (int r = 0; r < na; ++r) {
    if (half_width >= m) {
      t.lo[r] = 0, t.hi[r] = std::min(m, r * t.max_step);
      continue;
    }
    int c = CyclicIndex(centre[(start + r) % na] - d_start, m);
    if (r > na / 2 && c < m / 4) c += m;
    if (r < na / 2 && c > 3 * m / 4) c -= m;
    t.lo[r] = std::max(0, c - half_width);
    t.hi[r] = std::min({m, r * t.max_step, c + half_width});
  }
  t.lo[0] = t.hi[0] = 0;
  t.width = 1;
  for (int r = 0; r < na; ++r) t.width = std::max(t.width, t.hi[r] - t.lo[r] + 1);
  t.d.assign(static_cast<std::size_t>(na) * t.width, kInf);
  t.back.assign(static_cast<std::size_t>(na) * t.width, 0);
  return t;
}

std::vector<double> TraceCycleAlignment(const CycleAlignment& t) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int na = t.na, m = t.m;
  // The last point's step (or gap) that closes the cycle at m.
  double best = kInf;
  int k = -1;
  for (int st = 0; st <= t.max_step && st <= m; ++st) {
    const int kk = m - st;
    if (kk < t.lo[na - 1] || kk > t.hi[na - 1]) continue;
    const double v = t.d[t.at(na - 1, kk)] + t.step_cost[st];
    if (v < best) best = v, k = kk;
  }
  if (t.gaps) {
    CycleAlignment::GapFrom from_last{kInf, -1, t.lo[na - 1]};
    const double v = t.GapInto(na - 1, m, &from_last);
    if (v < best) best = v, k = from_last.arg;
  }
  if (k < 0) return {};
  std::vector<double> out(na);
  for (int r = na - 1; r >= 0; --r) {
    out[(t.start + r) % na] = t.d_start + k;
    if (r > 0) k -= t.back[t.at(r, k)];
  }
  return out;
}

}  // namespace cmotion
