// The flow baseline: the whole frames interpolated along dense optical flow.
#pragma once

#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

/// The whole frames `s` (M_s) and `e` (M_e) interpolated along dense
/// optical flow (DIS) both ways, masks carried alike, into `result`.
void FillByFlow(const ClipFrame& s, const ClipFrame& e, GapResult* result);

}  // namespace cmotion::repair
