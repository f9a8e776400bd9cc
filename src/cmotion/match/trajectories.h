// Point trajectories through a sequence (paper §II.A.2's input): the
// frame-to-frame correspondences chained from the first frame on.
#pragma once

#include <vector>

#include "cmotion/core/types.h"
#include "cmotion/match/correspondence.h"

namespace cmotion {

/// How frame t+1's points are chosen.
enum class ChainMode {
  /// Frame t+1 keeps its own uniform samples; point i moves to the sample
  /// its frame-t sample was matched to (eq. 4's π', a permutation).
  kOwnSamples,
  /// Points are carried: point i at frame t+1 is the final (sub-sample)
  /// match on frame t+1's contour of point i at frame t.
  kTracked,
  /// As kOwnSamples, then every frame's points are re-aligned against frame
  /// 0's shape contexts within a band around the chained positions
  /// (CorrespondNear), and the chain goes on from the re-aligned samples:
  /// descriptor errors do not accumulate from frame to frame.
  kAnchored,
};

/// The correspondence options reference trajectories are chained with: the
/// defaults without the local turning term and without gaps. Anchoring
/// re-aligns frames far from frame 0 against it, where the turn at a bending
/// joint has changed; with the term, animate's texture error rose from 20.30
/// to 20.70. The synthesized outline is made of the reference's points, which
/// must spread over the inner sides of legs that part; with gaps animate's
/// mean IoU fell from 0.876 to 0.863. Nor are crossed limbs realigned
/// swapped: the outline is synthesized in the photo's contour order, which
/// legs followed onto each other's side make cross itself (mean IoU 0.881
/// to 0.866; docs/paper-map.md).
CorrespondenceOptions TrajectoryCorrespondenceOptions();

/// Trajectories of the points of contours[0] through every contour (each
/// closed, same orientation). Returns one 2 by n block per frame: column i
/// is point i in that frame.
std::vector<Points2> ChainTrajectories(const std::vector<Contour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode);

/// The same on contours already described with `options` (Describe), for
/// callers that use the shape contexts elsewhere too; the consecutive
/// frames' matches on up to ThreadCount(threads) threads (the result is the
/// same for any count).
std::vector<Points2> ChainTrajectories(const std::vector<DescribedContour>& contours,
                                       const CorrespondenceOptions& options, ChainMode mode,
                                       int threads = 0);

/// Takes the frame-to-frame sliding out of `trajectories` (one 2 by n block
/// per frame, each point on `contours[t]`): each point's positions are
/// averaged over neighbouring frames (a Gaussian of `sigma` frames, cut
/// symmetrically at the sequence's ends so that steady motion is not
/// delayed), only the average's component along the contour is kept, and
/// the point is put back on its frame's contour near where it was. Frame 0
/// is kept. sigma = 0: unchanged.
void SmoothAlongContours(std::vector<Points2>* trajectories, const std::vector<Contour>& contours,
                         double sigma);

}  // namespace cmotion
