// The span search (eq. 16 with context): the reference span whose postures
// best match the good frames either side of a gap.
#pragma once

#include <vector>

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion {

/// The silhouettes' heights (pixels) for the span search's second term:
/// how a candidate span's heights change from frame to frame against how
/// the clip's do (a squat's depth, raised arms), which the shape distance
/// across two bodies tells only weakly.
struct SpanHeights {
  std::vector<double> before, after;  // the context frames', as in FindSpans
  std::vector<double> reference;      // every reference frame's
  /// Its weight against the mean shape distance.
  double weight = 1.0;
};

/// Eq. 16 with context: `before[k][t]` is the shape distance of the k-th
/// good frame before the gap (clip index before_index[k], nearest first) to
/// reference frame t; `after` likewise. Two-sided: every start < end within
/// the rates, each context frame compared with the reference frame at its
/// own time along the span (interpolated), cost the mean. One-sided (one of
/// the two empty): the rate from the context's fit (1 when there is none).
/// With `heights`, each span's cost adds weight × the mean, over the
/// context frames, of |log(h_c / h_0) − log(h_ref(τ_c) / h_ref(τ_0))|, the
/// heights relative to those of the frame nearest the gap (M_s when there
/// is one; M_e is then one of the c); and rate_weight × |log2 rate|. Returns the `keep` best, best
/// first; empty when no span fits.
std::vector<SpanChoice> FindSpans(const std::vector<std::vector<double>>& before,
                                  const std::vector<int>& before_index,
                                  const std::vector<std::vector<double>>& after,
                                  const std::vector<int>& after_index, const FrameSpan& gap,
                                  double min_rate, double max_rate, int keep = 4,
                                  const SpanHeights* heights = nullptr, double rate_weight = 0);

namespace repair {

/// The span search's outcome: the orientation of the reference used (as it
/// is or mirrored, the one the gap's ends are nearer to) and the best spans,
/// best first (FindSpans; empty when none fits).
struct SpanSearch {
  bool mirrored = false;
  std::vector<SpanChoice> spans;
};

/// Eq. 16 with context for one gap: the distances of M_s, M_e and up to
/// RepairOptions::context more good frames each side to every reference
/// frame, with their heights (SpanHeights), searched by FindSpans.
SpanSearch SearchSpans(const GapContext& context, const RepairReference& reference,
                       const RepairOptions& options);

}  // namespace repair
}  // namespace cmotion
