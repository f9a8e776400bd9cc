#include "cmotion/pipeline/repair/repair_gap.h"

#include <string>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/pipeline/repair/flow.h"
#include "cmotion/pipeline/repair/hold.h"
#include "cmotion/pipeline/repair/layers.h"
#include "cmotion/pipeline/repair/linear.h"
#include "cmotion/pipeline/repair/paper.h"
#include "cmotion/pipeline/repair/templates.h"

namespace cmotion {
namespace {

// A gap with a good frame on one side at least (else InputError), its
// frames of the right types.
void CheckContext(const GapContext& context) {
  if (context.before.empty() && context.after.empty()) {
    throw InputError("--missing", "gap " + std::to_string(context.gap.first) + "-" +
                                      std::to_string(context.gap.last) +
                                      " has no good frame on either side");
  }
  for (const auto* side : {&context.before, &context.after}) {
    for (const ClipFrame& f : *side) {
      CMOTION_CHECK(f.image.type() == CV_8UC3 && f.mask.type() == CV_8UC1 &&
                    f.mask.size() == f.image.size());
    }
  }
}

// `reference` may be null only for a method that needs none.
GapResult RepairGapFrom(const GapContext& context, const RepairReference* reference,
                        const RepairOptions& options) {
  options.Check();
  CMOTION_CHECK(reference != nullptr || !NeedsReference(options.method))
      << "method " << RepairMethodName(options.method) << " needs a reference";
  GapResult result;
  result.gap = context.gap;
  CheckContext(context);
  if (!context.before.empty()) result.before = context.before[0].index;
  if (!context.after.empty()) result.after = context.after[0].index;
  const bool two_sided = result.before >= 0 && result.after >= 0;
  result.method = RepairMethodName(options.method);
  const auto t0 = repair::Clock::now();
  switch (options.method) {
    case RepairMethod::kPaper:
      repair::FillByPaper(context, *reference, options, &result);
      return result;
    case RepairMethod::kHold:
      repair::FillByHold(context.before.empty() ? context.after[0] : context.before[0], &result);
      break;
    case RepairMethod::kXu2008:
    case RepairMethod::kDing2007:
      repair::FillByTemplates(context, *reference, options, &result);
      return result;
    case RepairMethod::kLinear:
    case RepairMethod::kFlow:
      if (two_sided && options.method == RepairMethod::kFlow) {
        repair::FillByFlow(context.before[0], context.after[0], &result);
      } else {
        repair::FillByLinearOrHold(context, options.points, &result);
        if (!two_sided) result.note = "a gap at the clip's end has one side: held";
      }
      break;
  }
  result.synthesis_seconds = repair::Since(t0);
  return result;
}

}  // namespace

GapResult RepairGap(const GapContext& context, const RepairReference& reference,
                    const RepairOptions& options) {
  return RepairGapFrom(context, &reference, options);
}

GapResult RepairGap(const GapContext& context, const RepairOptions& options) {
  return RepairGapFrom(context, nullptr, options);
}

}  // namespace cmotion
