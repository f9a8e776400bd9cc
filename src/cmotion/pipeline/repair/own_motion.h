// The person's own motion as a gap's reference: the runs of good frames
// either side of the gap, when there is no reference or it matches poorly.
#pragma once

#include <vector>

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"

namespace cmotion {

/// The person's own good frames either side of a gap, in any order (they
/// are played in the order of their indices): the runs up to the next
/// missing frame (RepairClip gathers at most ClipRepairOptions::self_window
/// on each side).
struct OwnMotion {
  std::vector<ClipFrame> before, after;
};

/// Whether the person's own motion should be tried as this gap's reference:
/// with no reference (`with_reference` null) for a method that needs one,
/// or for the paper's method when the reference's best span costs more than
/// RepairOptions::own_motion_from.
bool WantsOwnMotion(const GapResult* with_reference, const RepairOptions& options);

/// The gap filled with each run of `own` (at least
/// RepairOptions::own_min_frames frames) as the reference; the result whose
/// best span costs least among those and `with_reference` (may be null) is
/// returned, its `reference_frames` naming the run used and its `note` why.
/// Throws InputError("--reference") when there is neither a usable run nor
/// `with_reference`.
GapResult RepairGapWithOwnMotion(const GapContext& context, const OwnMotion& own,
                                 const GapResult* with_reference, const RepairOptions& options);

}  // namespace cmotion
