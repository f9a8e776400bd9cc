#include "cmotion/pipeline/repair/paper.h"

#include <algorithm>
#include <string>
#include <vector>

#include "cmotion/pipeline/repair/blend.h"
#include "cmotion/pipeline/repair/composite.h"
#include "cmotion/pipeline/repair/layers.h"
#include "cmotion/pipeline/repair/linear.h"
#include "cmotion/pipeline/repair/span_search.h"
#include "cmotion/pipeline/repair/synthesis.h"

namespace cmotion::repair {
namespace {

// Why the best span cannot drive the synthesis (empty: it can): none fits,
// it costs more than RepairOptions::max_cost, or, two-sided, so much that
// the mix with linear would be linear's alone (`*linear_alone` then set).
std::string WhyNotSynthesize(const GapContext& context, const std::vector<SpanChoice>& spans,
                             const RepairOptions& options, bool* linear_alone) {
  if (spans.empty()) {
    return "no reference span fits the gap at rates " + std::to_string(options.min_rate) + "-" +
           std::to_string(options.max_rate);
  }
  const SpanChoice& span = spans[0];
  if (span.cost > options.max_cost) {
    return "the best reference span costs " + std::to_string(span.cost) + " > " +
           std::to_string(options.max_cost);
  }
  const bool two_sided = !context.before.empty() && !context.after.empty();
  if (two_sided && span.cost >= options.linear_mix_to) {
    *linear_alone = true;
    return "the best reference span costs " + std::to_string(span.cost) +
           ", past the linear mix's " + std::to_string(options.linear_mix_to);
  }
  return "";
}

// The weight of linear's shapes mixed into the synthesis for a span of
// `cost` (RepairOptions::linear_mix_from..linear_mix_to), mixed into `layers`.
double MixWithLinear(const GapContext& context, double cost, const RepairOptions& options,
                     std::vector<cv::Mat>* layers) {
  const double mix = std::clamp((cost - options.linear_mix_from) /
                                    std::max(1e-9, options.linear_mix_to - options.linear_mix_from),
                                0.0, 1.0);
  const bool two_sided = !context.before.empty() && !context.after.empty();
  if (!two_sided || mix <= 0) return 0;
  const std::vector<cv::Mat> linear = LinearGapLayers(context, options.points);
  for (int k = 0; k < context.gap.length(); ++k) {
    (*layers)[k] = BlendLayers((*layers)[k], linear[k], mix);
  }
  return mix;
}

}  // namespace

void FillByPaper(const GapContext& context, const RepairReference& reference,
                 const RepairOptions& options, GapResult* result) {
  auto t0 = Clock::now();
  SpanSearch search = SearchSpans(context, reference, options);
  result->mirrored = search.mirrored;
  result->spans = std::move(search.spans);
  result->search_seconds = Since(t0);
  bool linear_alone = false;
  const std::string why = WhyNotSynthesize(context, result->spans, options, &linear_alone);
  if (!why.empty()) {
    result->note = why;
    FillByLinearOrHold(context, options.points, result);
    if (linear_alone) result->linear_mix = 1;  // mixed with linear at full weight
    return;
  }
  t0 = Clock::now();
  result->method = "paper";
  const SpanChoice& span = result->spans[0];
  std::vector<cv::Mat> layers =
      SynthesizeAcrossGap(context, reference, result->mirrored, span, options);
  result->linear_mix = MixWithLinear(context, span.cost, options, &layers);
  Composite(layers, BackgroundFor(context), result);
  result->synthesis_seconds = Since(t0);
}

}  // namespace cmotion::repair
