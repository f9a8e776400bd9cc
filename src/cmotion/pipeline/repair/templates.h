// The template baselines (xu2008, ding2007): a sequence of reference frames
// chosen for the gap (XuSequence, DingSequence) driving M_s's person.
#pragma once

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// Fills `result` (its method set: xu2008 or ding2007, as
/// RepairOptions::method) from the sequence the method chooses; a gap with
/// one side is filled by the linear fallback (FillByLinearOrHold), the note
/// saying why.
void FillByTemplates(const GapContext& context, const RepairReference& reference,
                     const RepairOptions& options, GapResult* result);

}  // namespace cmotion::repair
