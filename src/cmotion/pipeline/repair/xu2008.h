// The xu2008 baseline's search (after Xu et al. 2008, motion cycle
// reconstruction).
#pragma once

#include <vector>

#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// The reference's frames as templates (RepairReference::templates),
/// rearranged into the sequence from the one nearest M_s (`near`: M_s's
/// distances to every reference frame) to the one nearest M_e (`far`), one
/// template a gap frame (`count`), whose consecutive shape distances (eq.
/// 16) sum least; a template is not repeated within two steps (the
/// sequence would stand still). By dynamic programming over (previous,
/// current) pairs. Returns count + 1 reference frames, M_s's first.
std::vector<int> XuSequence(const RepairReference& reference, bool mirrored,
                            const std::vector<double>& near, const std::vector<double>& far,
                            int count, int threads);

}  // namespace cmotion::repair
