#include "cmotion/match/crossed_limbs.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/match/correspondence.h"

namespace cmotion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNotComputed = -1e30;
// Stretches tried on either side of a split: kMinLimb, kMinLimb +
// kLimbStep, … up to a quarter of the contour.
constexpr int kMinLimb = 8, kLimbStep = 4;

// The dynamic-programming table of an order-preserving alignment of `rows`
// points with `width` positions: entry (t, c) is the least cost of points
// 0..t with point t at position c, `back` the position of point t − 1 on
// that path (empty when filled without the traceback).
struct Table {
  int width = 0;
  std::vector<double> cost;
  std::vector<int> back;
  const double* Row(int t) const { return cost.data() + static_cast<std::size_t>(t) * width; }
};

// The final stage's step and gap costs (AlignCycles, match/cycle_alignment.h):
// steps of 0 to 2u positions at stretch_penalty ((step − u) / u)², longer
// ones (gaps: material of b that a does not show) at gap_open + gap_extend
// per skipped sample, also before the first point and after the last.
class Stretch {
 public:
  Stretch(int u, const StretchCosts& o)
      : max_step_(2 * u),
        gap_open_(o.gap_open),
        extend_(o.gap_extend / u),
        step_cost_(StepCosts(u, o.stretch_penalty)) {}

  double Skip(int length) const { return length <= max_step_ ? 0.0 : gap_open_ + extend_ * length; }

  // Point t's costs from row_of(t) (a callable of the position), point t
  // searched within [lo[t], hi[t]] when `lo` and `hi` are given; the
  // traceback kept with kTrace.
  template <bool kTrace, class RowFn>
  Table Fill(const RowFn& row_of, int rows, int width, const std::vector<int>* lo = nullptr,
             const std::vector<int>* hi = nullptr) const {
    Table t;
    t.width = width;
    t.cost.assign(static_cast<std::size_t>(rows) * width, kInf);
    if (kTrace) t.back.assign(static_cast<std::size_t>(rows) * width, -1);
    auto range = [&](int r, int* from, int* to) {
      *from = lo != nullptr ? std::max(0, (*lo)[r]) : 0;
      *to = hi != nullptr ? std::min(width - 1, (*hi)[r]) : width - 1;
    };
    int from = 0, to = 0;
    range(0, &from, &to);
    {
      const auto cost = row_of(0);
      for (int c = from; c <= to; ++c) t.cost[c] = Skip(c) + cost(c);
    }
    int prev_from = from;
    for (int r = 1; r < rows; ++r) {
      const double* prev = t.Row(r - 1);
      double* row = t.cost.data() + static_cast<std::size_t>(r) * width;
      const auto cost = row_of(r);
      range(r, &from, &to);
      // The cheapest gap into c: min over c' <= c − max_step − 1 of
      // prev[c'] − extend c', folded in as c advances (from the previous
      // point's first reachable position).
      double run = kInf;
      int run_arg = -1, next = prev_from;
      // The gap's cost into c (kInf when none), run_arg its source.
      auto gap = [&](int c) {
        for (; next <= c - max_step_ - 1; ++next) {
          if (prev[next] - extend_ * next < run) run = prev[next] - extend_ * next, run_arg = next;
        }
        return gap_open_ > 0 && run_arg >= 0 ? run + gap_open_ + extend_ * c : kInf;
      };
      if (kTrace) {
        for (int c = from; c <= to; ++c) {
          double best = gap(c);
          int arg = best < kInf ? run_arg : -1;
          const int steps = std::min(max_step_, c);
          for (int st = 0; st <= steps; ++st) {
            const double v = prev[c - st] + step_cost_[st];
            if (v < best) best = v, arg = c - st;
          }
          if (best == kInf) continue;
          row[c] = best + cost(c);
          t.back[static_cast<std::size_t>(r) * width + c] = arg;
        }
      } else if (from <= to) {
        // The same minimum in passes over the whole row: the gaps, then
        // each step length (a minimum is exact in any order, so the table
        // is the traced one's to the bit).
        best_.resize(width);
        for (int c = from; c <= to; ++c) best_[c] = gap(c);
        for (int st = 0; st <= max_step_; ++st) {
          const double step = step_cost_[st];
          double* best = best_.data();
          for (int c = std::max(from, st); c <= to; ++c) {
            best[c] = std::min(best[c], prev[c - st] + step);
          }
        }
        for (int c = from; c <= to; ++c) {
          if (best_[c] != kInf) row[c] = best_[c] + cost(c);
        }
      }
      prev_from = from;
    }
    return t;
  }

  // The least cost of a path whose point `r` ends at or before `end`, the
  // rest of [0, end] skipped; its position in *at.
  double End(const Table& t, int r, int end, int* at = nullptr) const {
    double best = kInf;
    const double* row = t.Row(r);
    for (int c = 0; c <= std::min(end, t.width - 1); ++c) {
      const double v = row[c] + Skip(end - c);
      if (v < best) {
        best = v;
        if (at != nullptr) *at = c;
      }
    }
    return best;
  }

  // The positions of points 0..r on the path ending with point r at `at`.
  static std::vector<int> Trace(const Table& t, int r, int at) {
    std::vector<int> out(r + 1);
    for (int q = r; q >= 0; --q) {
      out[q] = at;
      if (q > 0) at = t.back[static_cast<std::size_t>(q) * t.width + at];
    }
    return out;
  }

 private:
  int max_step_;
  double gap_open_, extend_;
  std::vector<double> step_cost_;
  mutable std::vector<double> best_;  // Fill's row of minima (no traceback)
};

// The state the steps share: a's n_a points aligned at unrolled dense
// positions `p` of b's m (u per sample).
struct Aligned {
  int na, m, u;
  const std::vector<double>& p;
  // A dense offset wrapped to (−m/2, m/2].
  double Wrap(double d) const {
    d = std::fmod(d, static_cast<double>(m));
    if (d > 0.5 * m) d -= m;
    if (d <= -0.5 * m) d += m;
    return d;
  }
  // Point i's position (any integer i), unrolled near `near`.
  double Near(int i, double near) const { return near + Wrap(p[CyclicIndex(i, na)] - near); }
};

// A split: a point of a (the first of the stretch after the split) and a
// dense position of b (unrolled as the alignment is), with the colours'
// evidence that the limbs either side are swapped.
struct Split {
  int row;
  double dense;
  double evidence = 0;
};

constexpr int kSpan = 4, kRoots = 3;

// Each root of a, with b's side where the points around it are aligned;
// each root of b, with a's side at the points around the one aligned to it
// (where one contour's legs overlap, the other's part elsewhere than the
// alignment says).
std::vector<Split> FindSplits(const Contour& a, const Contour& b, const Aligned& al,
                              const LimbSwapOptions& options) {
  const std::vector<double>& p = al.p;
  std::vector<Split> splits;
  for (int r : ConcaveRoots(a, kSpan, options.min_turn, kRoots, options.skip_top)) {
    for (int off = -options.split_reach; off <= options.split_reach; off += 4) {
      splits.push_back({r, p[r] + al.Wrap(p[CyclicIndex(r + off, al.na)] - p[r])});
    }
  }
  for (int rb : ConcaveRoots(b, kSpan, options.min_turn, kRoots, options.skip_top)) {
    for (int i = 0; i < al.na; ++i) {
      const double here = al.Wrap(p[i] - al.u * rb),
                   before = al.Wrap(p[CyclicIndex(i - 1, al.na)] - al.u * rb);
      if (here >= 0 && before < 0) {
        for (int off = -options.row_reach; off <= options.row_reach; off += 2) {
          splits.push_back({CyclicIndex(i + off, al.na), p[i] - here});
        }
        break;
      }
    }
  }
  return splits;
}

// The stretches of b that the w points of a before a split and the w after
// it are aligned to: [back, split] and [split, front].
struct Ends {
  int back, split, front;
  bool valid;
};
Ends EndsOf(const Aligned& al, const Split& s, int w) {
  const double kb = al.Near(s.row - w, s.dense), kf = al.Near(s.row + w - 1, s.dense);
  return Ends{static_cast<int>(std::floor(kb)), static_cast<int>(std::lround(s.dense)),
              static_cast<int>(std::ceil(kf)),
              kb < s.dense - al.u && kf > s.dense + al.u && kf - kb < 0.75 * al.m};
}

// Squared distances between the mean colours of stretches of a and of b,
// from cumulative sums over two turns.
class MeanColours {
 public:
  MeanColours(const ColourRows& colour_a, const ColourRows& colour_b)
      : na_(static_cast<int>(colour_a.rows())),
        m_(static_cast<int>(colour_b.rows())),
        channels_(static_cast<int>(colour_a.cols())),
        sum_a_(ColourRows::Zero(2 * na_ + 1, channels_)),
        sum_b_(ColourRows::Zero(2 * m_ + 1, channels_)) {
    for (int i = 0; i < 2 * na_; ++i) sum_a_.row(i + 1) = sum_a_.row(i) + colour_a.row(i % na_);
    for (int k = 0; k < 2 * m_; ++k) sum_b_.row(k + 1) = sum_b_.row(k) + colour_b.row(k % m_);
  }
  // Between a's points [from_a, to_a) and b's dense positions [from_b, to_b).
  double Distance2(int from_a, int to_a, int from_b, int to_b) const {
    const int fa = CyclicIndex(from_a, na_), ca = std::max(1, to_a - from_a);
    const int fb = CyclicIndex(from_b, m_), cb = std::max(1, to_b - from_b);
    const double *a0 = &sum_a_(fa, 0), *a1 = &sum_a_(fa + ca, 0);
    const double *b0 = &sum_b_(fb, 0), *b1 = &sum_b_(fb + cb, 0);
    double d2 = 0;
    for (int ch = 0; ch < channels_; ++ch) {
      const double d = (a1[ch] - a0[ch]) / ca - (b1[ch] - b0[ch]) / cb;
      d2 += d * d;
    }
    return d2;
  }

 private:
  int na_, m_, channels_;
  ColourRows sum_a_, sum_b_;
};

// Evidence from the mean colours, over each width w: how much closer the
// two stretches of a are to b's two stretches the other way round than to
// the stretches the alignment gave them (true when that is so somewhere:
// the pair is looked at further only then), and, to rank the splits (their
// `evidence`), than to b's two stretches as the split cuts them; weighted
// by the stretches' length.
bool WeighEvidence(const Aligned& al, const MeanColours& colours, const std::vector<int>& widths,
                   std::vector<Split>* splits) {
  bool suspect = false;
  for (Split& s : *splits) {
    // Where the alignment put a's point s.row.
    const int aligned = static_cast<int>(std::lround(al.Near(s.row, s.dense)));
    for (int w : widths) {
      const Ends e = EndsOf(al, s, w);
      if (!e.valid) continue;
      const int r = s.row;
      const double swapped = colours.Distance2(r - w, r, e.split, e.front) +
                             colours.Distance2(r, r + w, e.back, e.split);
      const double kept = colours.Distance2(r - w, r, e.back, aligned) +
                          colours.Distance2(r, r + w, aligned, e.front);
      suspect = suspect || kept > swapped;
      const double cut = colours.Distance2(r - w, r, e.back, e.split) +
                         colours.Distance2(r, r + w, e.split, e.front);
      s.evidence = std::max(s.evidence, w * (cut - swapped));
    }
  }
  return suspect;
}

// The costs local(i, k), each computed once (the candidates' regions
// overlap).
class CostCache {
 public:
  CostCache(int na, int m, const std::function<double(int, int)>& local)
      : na_(na), m_(m), local_(local), cache_(static_cast<std::size_t>(na) * m, kNotComputed) {}
  // Point i's costs (i unrolled) at the dense positions k0 + dir c, c < m
  // (k0 unrolled, dir ±1).
  auto Row(int i, int k0, int dir) {
    const int ci = CyclicIndex(i, na_), base = CyclicIndex(k0, m_);
    double* row = cache_.data() + static_cast<std::size_t>(ci) * m_;
    return [row, ci, base, dir, m = m_, &local = local_](int c) {
      int k = base + dir * c;
      if (k >= m) k -= m;
      if (k < 0) k += m;
      double& v = row[k];
      if (v == kNotComputed) v = local(ci, k);
      return v;
    };
  }

 private:
  int na_, m_;
  const std::function<double(int, int)>& local_;
  std::vector<double> cache_;
};

// The best swap found: its gain over the kept alignment, a's split point
// r, the widths w1 (points before r) and w2 (after), and b's stretch.
struct Swap {
  double gain = 0;
  int row = 0, w1 = 0, w2 = 0, back = 0, split = 0, front = 0;
};

// One candidate split, each pair (w1, w2) of widths: the kept alignment of
// a's points r − w1 .. r + w2 − 1 on [back(w1), front(w2)] against the
// swapped one, points r − w1 .. r − 1 on [split, front(w2)] and points
// r .. r + w2 − 1 on [back(w1), split]. One table per w1 or w2 serves
// every pair: a's points after the split (swapped onto b's stretch before
// it) are filled backwards from their last point, at the split. Improves
// *best where a pair gains more.
void TrySplit(const Aligned& al, const Split& s, const std::vector<int>& widths,
              const Stretch& stretch, const StretchCosts& costs, double margin, CostCache& cache,
              Swap* best) {
  const int nw = static_cast<int>(widths.size()), reach = al.na / 4;
  const int r = s.row, split = static_cast<int>(std::lround(s.dense));
  std::vector<int> kb(nw), kf(nw);
  std::vector<bool> ok(nw);
  int k_lo = split, k_hi = split;
  for (int q = 0; q < nw; ++q) {
    const Ends e = EndsOf(al, s, widths[q]);
    kb[q] = e.back, kf[q] = e.front, ok[q] = e.valid;
    if (ok[q]) k_lo = std::min(k_lo, kb[q]), k_hi = std::max(k_hi, kf[q]);
  }
  if (k_hi - k_lo >= al.m || k_hi - split < 2 || split - k_lo < 2) return;
  Eigen::MatrixXd before = Eigen::MatrixXd::Constant(nw, nw, kInf),
                  after = Eigen::MatrixXd::Constant(nw, nw, kInf);
  const int width_before = k_hi - split + 1, width_after = split - k_lo + 1;
  for (int q1 = 0; q1 < nw; ++q1) {
    if (!ok[q1]) continue;
    const int w1 = widths[q1];
    const Table t = stretch.Fill<false>([&](int tt) { return cache.Row(r - w1 + tt, split, 1); },
                                        w1, width_before);
    for (int q2 = 0; q2 < nw; ++q2) before(q1, q2) = stretch.End(t, w1 - 1, kf[q2] - split);
  }
  for (int q2 = 0; q2 < nw; ++q2) {
    if (!ok[q2]) continue;
    const int w2 = widths[q2];
    const Table t = stretch.Fill<false>(
        [&](int tt) { return cache.Row(r + w2 - 1 - tt, split, -1); }, w2, width_after);
    for (int q1 = 0; q1 < nw; ++q1) after(q1, q2) = stretch.End(t, w2 - 1, split - kb[q1]);
  }
  for (int q1 = 0; q1 < nw; ++q1) {
    if (!ok[q1]) continue;
    const int w1 = widths[q1];
    const int rows = w1 + reach, width = k_hi - kb[q1] + 1;
    std::vector<int> lo(rows), hi(rows);
    for (int tt = 0; tt < rows; ++tt) {
      const double at = al.Near(r - w1 + tt, s.dense) - kb[q1];
      lo[tt] = static_cast<int>(std::floor(at)) - costs.band;
      hi[tt] = static_cast<int>(std::ceil(at)) + costs.band;
    }
    const Table kept = stretch.Fill<false>(
        [&](int tt) { return cache.Row(r - w1 + tt, kb[q1], 1); }, rows, width, &lo, &hi);
    for (int q2 = 0; q2 < nw; ++q2) {
      const int w2 = widths[q2];
      if (!ok[q2] || kf[q2] - kb[q1] >= 0.75 * al.m) continue;
      const double keep = stretch.End(kept, w1 + w2 - 1, kf[q2] - kb[q1]);
      const double gain = keep - before(q1, q2) - after(q1, q2) - margin * (w1 + w2);
      if (gain > best->gain) *best = {gain, r, w1, w2, kb[q1], split, kf[q2]};
    }
  }
}

// The swapped alignment of the best pair, traced back (the tables again,
// now for one pair, their costs from the cache), written into *p; returns
// the points moved, in a's order.
std::vector<int> ApplySwap(const Swap& best, int na, const Stretch& stretch, CostCache& cache,
                           std::vector<double>* p) {
  const int r = best.row;
  {
    const int width = best.front - best.split + 1;
    const Table t = stretch.Fill<true>(
        [&](int tt) { return cache.Row(r - best.w1 + tt, best.split, 1); }, best.w1, width);
    int at = 0;
    stretch.End(t, best.w1 - 1, width - 1, &at);
    const std::vector<int> c = Stretch::Trace(t, best.w1 - 1, at);
    for (int q = 0; q < best.w1; ++q) (*p)[CyclicIndex(r - best.w1 + q, na)] = best.split + c[q];
  }
  {
    const int width = best.split - best.back + 1;
    const Table t = stretch.Fill<true>(
        [&](int tt) { return cache.Row(r + best.w2 - 1 - tt, best.split, -1); }, best.w2, width);
    int at = 0;
    stretch.End(t, best.w2 - 1, width - 1, &at);
    const std::vector<int> c = Stretch::Trace(t, best.w2 - 1, at);
    for (int q = 0; q < best.w2; ++q)
      (*p)[CyclicIndex(r + best.w2 - 1 - q, na)] = best.split - c[q];
  }
  std::vector<int> moved(best.w1 + best.w2);
  for (int q = 0; q < best.w1 + best.w2; ++q) moved[q] = CyclicIndex(r - best.w1 + q, na);
  std::sort(moved.begin(), moved.end());
  return moved;
}

}  // namespace

std::vector<int> ConcaveRoots(const Contour& c, int span, double min_turn, int count,
                              double skip_top) {
  const int n = static_cast<int>(c.cols());
  const double top = c.row(1).minCoeff();
  const double below = top + skip_top * (c.row(1).maxCoeff() - top);
  const TurningMatrix turn = TurningAngles(c, span, 1);
  // TurningAngles is positive at convex corners of a positive-area contour.
  const double sign = SignedArea2(c) > 0 ? 1.0 : -1.0;
  std::vector<std::pair<double, int>> roots;
  for (int i = 0; i < n; ++i) {
    const double t = sign * turn(i, 0);
    if (t > -min_turn || c(1, i) < below) continue;
    bool deepest = true;
    for (int r = 1; r <= span && deepest; ++r) {
      deepest =
          sign * turn(CyclicIndex(i - r, n), 0) >= t && sign * turn(CyclicIndex(i + r, n), 0) > t;
    }
    if (deepest) roots.push_back({t, i});
  }
  std::sort(roots.begin(), roots.end());
  std::vector<int> out;
  for (std::size_t k = 0; k < roots.size() && static_cast<int>(out.size()) < count; ++k) {
    out.push_back(roots[k].second);
  }
  return out;
}

std::vector<int> SwapCrossedLimbs(const Contour& a, const Contour& b, int u,
                                  const ColourRows& colour_a, const ColourRows& colour_b,
                                  const std::function<double(int, int)>& local,
                                  const LimbSwapOptions& options, const StretchCosts& costs,
                                  std::vector<double>* pos) {
  const int na = static_cast<int>(a.cols()), m = u * static_cast<int>(b.cols());
  CMOTION_CHECK(u >= 1 && static_cast<int>(pos->size()) == na && colour_a.rows() == na &&
                colour_b.rows() == m && colour_a.cols() == colour_b.cols())
      << "SwapCrossedLimbs: sizes";
  const Aligned al{na, m, u, *pos};
  std::vector<Split> splits = FindSplits(a, b, al, options);
  if (splits.empty()) return {};
  // Stretches tried on either side of a split: kMinLimb, kMinLimb +
  // kLimbStep, … up to a quarter of the contour.
  std::vector<int> widths;
  for (int w = kMinLimb; w <= na / 4; w += kLimbStep) widths.push_back(w);
  if (widths.empty()) return {};
  if (!WeighEvidence(al, MeanColours(colour_a, colour_b), widths, &splits)) return {};
  std::stable_sort(splits.begin(), splits.end(),
                   [](const Split& x, const Split& y) { return x.evidence > y.evidence; });
  // The most promising splits realigned both ways.
  const Stretch stretch(u, costs);
  CostCache cache(na, m, local);
  Swap best;
  for (int candidate = 0; candidate < std::min<int>(options.candidates, splits.size());
       ++candidate) {
    if (!(splits[candidate].evidence > 0)) break;
    TrySplit(al, splits[candidate], widths, stretch, costs, options.margin, cache, &best);
  }
  if (best.w1 == 0) return {};
  return ApplySwap(best, na, stretch, cache, pos);
}

}  // namespace cmotion
