// The ways a gap is filled: the paper's (eq. 16 span search and synthesis)
// and the baselines it is measured against.
#pragma once

#include <string>
#include <vector>

namespace cmotion {

/// How a gap is filled.
enum class RepairMethod {
  kPaper,   // eq. 16 span search, the span resampled, lever synthesis, ARAP, texture
  kHold,    // the frame before the gap repeated (after it, for a gap at the start)
  kLinear,  // corresponded contours interpolated linearly, textured by the same renderer
  kFlow,    // the whole frames interpolated along dense optical flow (DIS)
  /// After Xu et al. 2008: the reference's frames as templates, rearranged
  /// into the sequence from M_s's nearest to M_e's nearest whose consecutive
  /// shape distances sum least, driving M_s's person.
  kXu2008,
  /// After Ding et al. 2007: silhouettes embedded by LLE, the gap's points
  /// interpolated between M_s's and M_e's, each frame the reference posture
  /// nearest its point, driving M_s's person.
  kDing2007,
};
/// Every method's name, as `--method` takes it.
std::vector<std::string> RepairMethodNames();
/// Throws InputError("--method") for an unknown name.
RepairMethod RepairMethodByName(const std::string& name);
/// The name of `method` (RepairMethodNames).
std::string RepairMethodName(RepairMethod method);
/// Whether the method draws on a reference motion (kPaper, kXu2008,
/// kDing2007); kHold, kLinear and kFlow use the frames beside the gap alone.
bool NeedsReference(RepairMethod method);

}  // namespace cmotion
