// Every gap of a clip repaired: with the reference (side by side when there
// are as many gaps as threads), then the person's own motion where it is
// wanted (no reference, or one that matches the gap poorly).
#pragma once

#include <vector>

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/gap_frames.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// Whether the gaps are filled from their context alone: no reference, and
/// a method that needs none (NeedsReference).
bool ReferenceFree(const RepairReference* reference, const RepairOptions& options);

/// The gaps of `contexts` repaired with `reference` (null: the person's own
/// motion, or the context alone for a method that needs no reference), the
/// runs of the own motion gathered from `frames` where wanted
/// (WantsOwnMotion). The same results for any RepairOptions::threads.
std::vector<GapResult> RepairClipGaps(const std::vector<GapContext>& contexts,
                                      const RepairReference* reference,
                                      const RepairOptions& options, GapFrames* frames);

}  // namespace cmotion::repair
