// The reference's motion inside its silhouette (an arm swinging in front of
// the chest, a leg crossing the other), which its contour does not see:
// dense optical flow (DIS) of its colour frames, followed from its start
// frame on, carried onto the photo's mesh as soft interior ARAP handles
// beside the contour's firm ones (issue 36; the paper's self-occlusion
// limitation, §IV).
#pragma once

#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/render/mesh.h"

namespace cmotion {

struct InteriorMotionOptions {
  /// The flow is computed on the two silhouettes' box at this fraction of
  /// the reference's size (0 < scale <= 1).
  double scale = 1.0;
  /// Frame to frame, the points carried step by step (true), or from the
  /// start frame to each frame directly (false).
  bool chain = true;
  /// The interior handles' weight relative to the contour's
  /// (ArapOptions::handle_weight), 0 < weight.
  double weight = 0.05;
  /// Interior vertices nearer the photo's contour than this (pixels) get no
  /// target: the flow at a silhouette's edge mixes in the background.
  double contour_margin = 4;
  /// A carried point is trusted while it stays inside the silhouette and
  /// its colour stays within this mean absolute difference over B, G and R
  /// (0-255) of where it came from; once lost (chained) it follows the
  /// outline alone.
  double colour_tolerance = 40;
  void Check() const;
};

/// Points of the reference's start frame carried through its frames.
struct CarriedPoints {
  /// One 2 by m block per frame (block 0: the points themselves), pixels.
  std::vector<Points2> points;
  /// Per frame, per point: 1 where the flow carried it and it held (inside
  /// the silhouette, its colour kept), 0 where it is lost.
  std::vector<std::vector<char>> trusted;
};

/// The flow's displacement (pixels) at each of `points` (2 by m) of frame
/// `a` (CV_8UC3 or CV_8UC4) into frame `b` (same size and type), computed
/// on the box of both masks (CV_8UC1, 0/255) at `options.scale`.
Points2 FlowAt(const cv::Mat& image_a, const cv::Mat& mask_a, const cv::Mat& image_b,
               const cv::Mat& mask_b, const Points2& points, const InteriorMotionOptions& options);

/// `points` (2 by m, pixels of frame 0) carried through frames 0 … count-1
/// (`image(t)`, `mask(t)`), chained or direct (InteriorMotionOptions::chain),
/// each frame's flow computed once, `threads` at a time (0: every core).
CarriedPoints CarryByFlow(const Points2& points, int count,
                          const std::function<cv::Mat(int)>& image,
                          const std::function<cv::Mat(int)>& mask,
                          const InteriorMotionOptions& options, int threads = 0);

/// The photo mesh's interior vertices as handles that follow the
/// reference's interior motion: each placed in the reference's start frame
/// by a TPS from the photo's contour S_1 to its partners there, carried
/// there by the flow (CarryByFlow), and brought back into the output frame
/// by a TPS from the partners at that frame to the synthesized contour S_t
/// (as a displacement from its place at the start, so that the two TPS'
/// round trip adds nothing). A lost point follows the outline: a TPS from
/// S_1 to S_t.
class InteriorTargets {
 public:
  /// `mesh`: the photo's mesh (its first boundary_handles vertices S_1);
  /// `partners0`: each of S_1's points' partner on the reference's start
  /// frame (2 by n, its pixels); `synthesized0`: S_0 synthesized for the
  /// start frame (2 by n).
  InteriorTargets(const TriangleMesh& mesh, const Points2& partners0, const Points2& synthesized0,
                  const InteriorMotionOptions& options = {});

  /// The interior vertices given targets (mesh indices, increasing).
  const std::vector<int>& vertices() const { return vertices_; }
  /// Their places in the reference's start frame (2 by m): what to carry.
  const Points2& in_reference() const { return in_reference_; }

  /// The vertices' targets (2 by m) for an output frame: `carried` and
  /// `trusted` their places in the reference frame it follows (CarryByFlow),
  /// `partners` S_1's partners on that frame (its pixels, 2 by n) and
  /// `synthesized` S_t (2 by n).
  Points2 At(const Points2& carried, const std::vector<char>& trusted, const Points2& partners,
             const Points2& synthesized) const;

 private:
  Points2 contour_;  // S_1
  std::vector<int> vertices_;
  Points2 rest_;           // their rest positions (2 by m)
  Points2 in_reference_;   // q_0
  Points2 back_at_start_;  // q_0 mapped by the TPS from the partners to S_0
};

}  // namespace cmotion
