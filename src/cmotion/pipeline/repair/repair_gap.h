// One gap repaired by the method RepairOptions names.
#pragma once

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion {

/// Fills one gap. Throws InputError when the gap has no good frame on
/// either side, or the reference has fewer than two frames.
GapResult RepairGap(const GapContext& context, const RepairReference& reference,
                    const RepairOptions& options);
/// The same for a method that needs no reference (NeedsReference false);
/// a CheckError for one that does.
GapResult RepairGap(const GapContext& context, const RepairOptions& options);

}  // namespace cmotion
