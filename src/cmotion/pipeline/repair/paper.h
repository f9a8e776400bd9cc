// The paper's repair of one gap (§III experiment 2): the span search, the
// fallbacks of a span that matches poorly, the synthesis both ways, the mix
// with linear, composited over the gap's background.
#pragma once

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// Fills `result` (its gap, ends and method set) by the paper's method; a
/// gap no span serves well enough is filled by the linear fallback
/// (FillByLinearOrHold), `result->note` saying why.
void FillByPaper(const GapContext& context, const RepairReference& reference,
                 const RepairOptions& options, GapResult* result);

}  // namespace cmotion::repair
