#include "cmotion/pipeline/animate/chain.h"

#include <chrono>

#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/animate/result.h"

namespace cmotion {

ChainedMotion ChainMotion(const DescribedReference& reference, const AnimateOptions& options,
                          int frame_width, int threads, AnimateTimings* timings) {
  ChainedMotion motion;
  // Reference trajectories from M_0's samples (eq. 1-4 and the final
  // alignment, frame to frame).
  CorrespondenceOptions chaining = TrajectoryCorrespondenceOptions();
  chaining.appearance_weight = options.reference_colour_weight;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Points2>& traj = motion.trajectories;
  traj = ChainTrajectories(reference.described, chaining, options.chain, threads);
  timings->chaining = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.use_manifold && traj.size() >= 3) {
    traj = ContourManifold(traj, {}).back_projected();
  }
  SmoothAlongContours(&traj, reference.contours, options.trajectory_smoothing);
  if (options.perspective) {
    motion.perspective = FitPerspective(traj, 0.5 * frame_width, options.perspective_options);
    for (std::size_t t = 0; t < traj.size(); ++t) {
      traj[t] = RemovePerspective(motion.perspective, static_cast<int>(t), traj[t]);
    }
  }
  return motion;
}

}  // namespace cmotion
