// The hold baseline: the frame beside the gap repeated.
#pragma once

#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

/// Every gap frame the frame `from` repeated, into `result`.
void FillByHold(const ClipFrame& from, GapResult* result);

}  // namespace cmotion::repair
