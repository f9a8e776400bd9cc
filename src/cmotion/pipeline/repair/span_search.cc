#include "cmotion/pipeline/repair/span_search.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cmotion/core/check.h"
#include "cmotion/core/median.h"
#include "cmotion/core/parallel.h"
#include "cmotion/pipeline/repair/end_distances.h"
#include "cmotion/pipeline/repair/layers.h"

namespace cmotion {
namespace {

// A distance table at fractional reference time `tau` (inside [0, m-1]).
double At(const std::vector<double>& d, double tau) {
  const int k = std::min(static_cast<int>(std::floor(tau)), static_cast<int>(d.size()) - 2);
  const double w = tau - k;
  return (1 - w) * d[k] + w * d[k + 1];
}

// The candidates best first, each at least 3 frames (start plus end) from
// every better one kept, `keep` at most.
std::vector<SpanChoice> Distinct(std::vector<SpanChoice> all, int keep) {
  std::sort(all.begin(), all.end(),
            [](const SpanChoice& a, const SpanChoice& b) { return a.cost < b.cost; });
  std::vector<SpanChoice> kept;
  for (const SpanChoice& c : all) {
    if (static_cast<int>(kept.size()) >= keep) break;
    bool near = false;
    for (const SpanChoice& k : kept) {
      near = near || std::abs(k.start - c.start) + std::abs(k.end - c.end) < 3;
    }
    if (!near) kept.push_back(c);
  }
  return kept;
}

// One side's context frames: their distance tables to the reference (the
// frame nearest the gap first), clip indices, the median of each table and
// their heights (null: no height term).
struct Side {
  const std::vector<std::vector<double>>& d;
  const std::vector<int>& index;
  std::vector<double> median;
  const std::vector<double>* heights;
};

Side SideOf(const std::vector<std::vector<double>>& d, const std::vector<int>& index,
            const std::vector<double>* heights) {
  Side side{d, index, {}, heights};
  for (const auto& row : d) side.median.push_back(Median(row));
  return side;
}

// Adds the distance of each context frame to the reference at its own time
// along the span: `tau0` at the frame nearest the gap, `direction` the way
// away from the gap. A frame whose time falls outside the reference (`m`
// frames) costs the median of its distances (what a span cannot show is not
// taken for a match: else a span near an end of the reference, its context
// outside, would cost only its boundary frames).
void AddSideCost(const Side& side, double tau0, double rate, int direction, int m, double* sum,
                 int* n) {
  for (std::size_t k = 0; k < side.d.size(); ++k) {
    const double tau = tau0 + direction * std::abs(side.index[k] - side.index[0]) * rate;
    *sum += tau < 0 || tau > m - 1 ? side.median[k] : At(side.d[k], tau);
    ++*n;
  }
}

// The height term: each context frame's height relative to that of the one
// nearest the gap (`h0` at reference time `tau0`) against the reference's
// (`reference`) at its own time.
void AddHeightCost(const std::vector<double>& reference, const Side& side, double tau_near,
                   double rate, int direction, double h0, double tau0, double* sum, int* n) {
  const int m = static_cast<int>(reference.size());
  const std::vector<double>& h = *side.heights;
  const double r0 = std::log(At(reference, tau0));
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double tau = tau_near + direction * std::abs(side.index[k] - side.index[0]) * rate;
    if (tau < 0 || tau > m - 1 || (tau == tau0 && h[k] == h0)) continue;
    *sum += std::abs(std::log(h[k] / h0) - (std::log(At(reference, tau)) - r0));
    ++*n;
  }
}

// Every start < end within the rates, both sides' context frames compared.
std::vector<SpanChoice> TwoSidedSpans(const Side& before, const Side& after, int m, double min_rate,
                                      double max_rate, const SpanHeights* heights,
                                      double rate_weight) {
  std::vector<SpanChoice> all;
  const int s = before.index[0], e = after.index[0];
  for (int ts = 0; ts < m; ++ts) {
    for (int te = ts + 1; te < m; ++te) {
      const double rate = static_cast<double>(te - ts) / (e - s);
      if (rate < min_rate || rate > max_rate) continue;
      double sum = 0;
      int n = 0;
      AddSideCost(before, ts, rate, -1, m, &sum, &n);
      AddSideCost(after, te, rate, +1, m, &sum, &n);
      double cost = sum / n + rate_weight * std::abs(std::log2(rate));
      if (heights != nullptr && heights->weight > 0) {
        double hs = 0;
        int hn = 0;
        const double h0 = heights->before[0];
        AddHeightCost(heights->reference, before, ts, rate, -1, h0, ts, &hs, &hn);
        AddHeightCost(heights->reference, after, te, rate, +1, h0, ts, &hs, &hn);
        if (hn > 0) cost += heights->weight * hs / hn;
      }
      all.push_back({ts, te, rate, cost});
    }
  }
  return all;
}

// One side (`forward`: the frames before the gap): the rate from the
// context's fit, on a geometric grid; with no context, or a tie, the one
// nearest 1 (a tiny cost per octave from it).
std::vector<SpanChoice> OneSidedSpans(const Side& side, bool forward, int m, int count,
                                      double min_rate, double max_rate, const SpanHeights* heights,
                                      double rate_weight) {
  std::vector<double> rates = {1.0};
  for (int k = 0; k <= 24; ++k) rates.push_back(min_rate * std::pow(max_rate / min_rate, k / 24.0));
  const int direction = forward ? -1 : +1;
  std::vector<SpanChoice> all;
  for (int t = 0; t < m; ++t) {
    for (double rate : rates) {
      if (rate < min_rate || rate > max_rate) continue;
      const double reach = count * rate;  // the gap's far frame from the near one
      if (forward ? t + reach > m - 1 : t - reach < 0) continue;
      double sum = 0;
      int n = 0;
      AddSideCost(side, t, rate, direction, m, &sum, &n);
      double cost = sum / n + (rate_weight + 1e-6) * std::abs(std::log2(rate));
      if (heights != nullptr && heights->weight > 0) {
        double hs = 0;
        int hn = 0;
        AddHeightCost(heights->reference, side, t, rate, direction, (*side.heights)[0], t, &hs,
                      &hn);
        if (hn > 0) cost += heights->weight * hs / hn;
      }
      if (forward)
        all.push_back({t, std::min(m - 1, static_cast<int>(std::ceil(t + reach))), rate, cost});
      else
        all.push_back({std::max(0, static_cast<int>(std::floor(t - reach))), t, rate, cost});
    }
  }
  return all;
}

}  // namespace

std::vector<SpanChoice> FindSpans(const std::vector<std::vector<double>>& before,
                                  const std::vector<int>& before_index,
                                  const std::vector<std::vector<double>>& after,
                                  const std::vector<int>& after_index, const FrameSpan& gap,
                                  double min_rate, double max_rate, int keep,
                                  const SpanHeights* heights, double rate_weight) {
  CMOTION_CHECK(!before.empty() || !after.empty());
  CMOTION_CHECK(before.size() == before_index.size() && after.size() == after_index.size());
  const int m = static_cast<int>(before.empty() ? after[0].size() : before[0].size());
  CMOTION_CHECK_GE(m, 2);
  if (heights != nullptr) {
    CMOTION_CHECK(heights->before.size() == before.size() &&
                  heights->after.size() == after.size() &&
                  static_cast<int>(heights->reference.size()) == m);
  }
  const Side b = SideOf(before, before_index, heights ? &heights->before : nullptr);
  const Side a = SideOf(after, after_index, heights ? &heights->after : nullptr);
  if (!before.empty() && !after.empty()) {
    return Distinct(TwoSidedSpans(b, a, m, min_rate, max_rate, heights, rate_weight), keep);
  }
  const bool forward = !before.empty();
  return Distinct(OneSidedSpans(forward ? b : a, forward, m, gap.length(), min_rate, max_rate,
                                heights, rate_weight),
                  keep);
}

namespace repair {
namespace {

// The context frames beyond M_s and M_e (`sides` - 1 at most each side):
// their distances to the reference in its orientation `mirrored`, one row a
// job, into before[1..] and after[1..].
void ContextDistances(const GapContext& context, const RepairReference& reference, bool mirrored,
                      const RepairOptions& options, std::vector<std::vector<double>>* before,
                      std::vector<std::vector<double>>* after) {
  const int nb = static_cast<int>(before->size()), na = static_cast<int>(after->size());
  const int more_before = std::max(0, nb - 1), more_after = std::max(0, na - 1);
  ParallelFor(
      more_before + more_after,
      [&](int job) {
        const bool is_before = job < more_before;
        const int k = 1 + (is_before ? job : job - more_before);
        const ClipFrame& frame = is_before ? context.before[k] : context.after[k];
        (is_before ? *before : *after)[k] =
            DistancesToReference(HistogramsOf(frame, options.points), reference, mirrored);
      },
      options.threads);
}

// The height term's tables: the context frames' heights and the reference's.
SpanHeights HeightsOf(const GapContext& context, const RepairReference& reference, std::size_t nb,
                      std::size_t na, double weight) {
  SpanHeights heights;
  heights.weight = weight;
  heights.reference = reference.heights();
  for (std::size_t k = 0; k < nb; ++k) heights.before.push_back(MaskHeight(context.before[k].mask));
  for (std::size_t k = 0; k < na; ++k) heights.after.push_back(MaskHeight(context.after[k].mask));
  return heights;
}

}  // namespace

SpanSearch SearchSpans(const GapContext& context, const RepairReference& reference,
                       const RepairOptions& options) {
  const int sides = options.context + 1;
  EndDistances ends = DistancesOfEnds(context, reference, options);
  const int nb = std::min<int>(sides, context.before.size());
  const int na = std::min<int>(sides, context.after.size());
  std::vector<std::vector<double>> before(nb), after(na);
  std::vector<int> before_index, after_index;
  for (int k = 0; k < nb; ++k) before_index.push_back(context.before[k].index);
  for (int k = 0; k < na; ++k) after_index.push_back(context.after[k].index);
  if (nb > 0) before[0] = std::move(ends.near);
  if (na > 0) after[0] = std::move(ends.far);
  ContextDistances(context, reference, ends.mirrored, options, &before, &after);
  const SpanHeights heights = HeightsOf(context, reference, nb, na, options.height_weight);
  SpanSearch search;
  search.mirrored = ends.mirrored;
  search.spans = FindSpans(before, before_index, after, after_index, context.gap, options.min_rate,
                           options.max_rate, 4, &heights, options.rate_weight);
  return search;
}

}  // namespace repair
}  // namespace cmotion
