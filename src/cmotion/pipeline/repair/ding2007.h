// The ding2007 baseline's search (after Ding et al. 2007).
#pragma once

#include <vector>

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// The reference's silhouettes and M_s's and M_e's, each cropped to its box
/// and scaled to 24 x 48, embedded together by LLE (2 dimensions, 8
/// neighbours); each gap frame's point (`count`) interpolated linearly
/// between M_s's and M_e's, and the reference frame nearest it in the
/// embedding taken for its posture. Returns count + 1 reference frames,
/// M_s's first.
std::vector<int> DingSequence(const GapContext& context, const RepairReference& reference,
                              bool mirrored, int count);

}  // namespace cmotion::repair
