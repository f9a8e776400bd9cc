// Filling the hole a person leaves in a photo: exemplar-based image
// completion in the manner of Wexler, Shechtman and Irani, "Space-Time
// Completion of Video" (IEEE TPAMI 2007), its nearest patches found by
// PatchMatch (Barnes et al., SIGGRAPH 2009). Coarse to fine: at each level
// every patch touching the hole is matched to its nearest wholly known
// patch, and every hole pixel becomes the weighted vote of the patches that
// cover it; the matches are carried to the next finer level.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace cmotion {

struct FillOptions {
  /// Patch half side: patches are (2 radius + 1) pixels square.
  int radius = 3;
  /// Vote-and-match rounds at the coarsest level and at the finest (linear
  /// in between).
  int coarse_rounds = 8;
  int fine_rounds = 3;
  /// PatchMatch passes (propagation and random search) per round.
  int passes = 3;
  /// The coarsest level is where the hole's deepest pixel is at most this
  /// far from known pixels (or the image's short side would fall below
  /// four patches).
  double coarsest_depth = 4.0;
  /// Levels whose hole has more pixels than this are not refined: the
  /// finest level that is is scaled up into the hole (a large photo's fill
  /// a little softer, in a second or two instead of ten).
  int most_refined = 60000;
  /// Random starts at the coarsest level; the best matched is refined.
  int starts = 4;
  std::uint64_t seed = 1;
  void Check() const;
};

/// `image` (CV_8UC3) with the pixels where `hole` (CV_8UC1, non-zero) is set
/// replaced by patches of the rest of the image. Deterministic for a seed.
/// An empty hole returns a copy; a hole with no wholly known patch left to
/// copy from falls back to cv::inpaint.
cv::Mat FillHole(const cv::Mat& image, const cv::Mat& hole, const FillOptions& options = {});

}  // namespace cmotion
