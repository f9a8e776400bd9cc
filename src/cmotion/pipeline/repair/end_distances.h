// The gap's two ends (M_s, M_e) against every reference frame (eq. 16), in
// the orientation of the reference they are nearer to.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// D(frame, reference t) for every t (eq. 16), from the frame's shape
/// contexts `h`, against the reference as it is or `mirrored`.
std::vector<double> DistancesToReference(const Eigen::MatrixXd& h, const RepairReference& reference,
                                         bool mirrored);

/// M_s's and M_e's eq. 16 distances to every reference frame (empty for a
/// missing end), in the orientation of the reference (as it is or mirrored,
/// a walker going the other way) that the ends are nearer to, each at its
/// best.
struct EndDistances {
  bool mirrored = false;
  std::vector<double> near, far;  // M_s's, M_e's
};

/// The ends' distances, the four tables (two ends, two orientations;
/// RepairOptions::allow_mirror) on RepairOptions::threads.
EndDistances DistancesOfEnds(const GapContext& context, const RepairReference& reference,
                             const RepairOptions& options);

}  // namespace cmotion::repair
