// animate's carving (docs/paper-map.md, "Topology: carving by the
// reference silhouette"): each frame's render cut where the reference
// frame it follows, carried onto it, shows background (pipeline/carve.h),
// and its holes that the reference covers filled (holes.h).
#pragma once

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/io/cropped_masks.h"
#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/photo.h"
#include "cmotion/pipeline/animate/reference.h"
#include "cmotion/pipeline/animate/synthesis.h"
#include "cmotion/pipeline/animate/timing.h"
#include "cmotion/pipeline/perspective.h"

namespace cmotion {

/// The carving of one run's frames: set up once (the gaps' sides from the
/// two bodies' widths, what the start frame already leaves out), then
/// applied to each frame. Holds references to its arguments.
class Carver {
 public:
  /// `reference`: all the reference's masks; `from_start`: its frames from
  /// the start on (their first is the start).
  Carver(const CroppedMasks& reference, const DescribedReference& from_start,
         const PreparedPhoto& photo, const PhotoOnReference& match, const Timeline& timeline,
         const PerspectiveTrend& perspective, const AnimateOptions& options);

  /// Where the sides of the carved gaps lie, pixels beyond the carried
  /// reference silhouette (< 0: inside it; 0 without carving).
  double inner_margin() const { return inner_margin_; }
  /// The photo's parts that the reference's start frame already leaves out
  /// (255; empty: none or not asked for), carried with the texture.
  const cv::Mat& start_excess() const { return start_excess_; }

  /// Carves output frame `t` (synthesized contour `targets`): `person`
  /// (BGRA, straight alpha) and its alpha `alpha` (CV_8UC1), both changed
  /// inside `box` (the render's bounding box) alone; `carried_excess`: the
  /// start excess carried to the frame (may be empty).
  void Carve(int t, const Points2& targets, const cv::Rect& box, const cv::Mat& carried_excess,
             cv::Mat* person, cv::Mat* alpha) const;

 private:
  // What the carving keeps of frame t's render (coverage `alpha`): empty
  // where the render is empty; `carried` and `roi` get the reference frame
  // carried onto it and where.
  cv::Mat Keep(int t, const Points2& targets, const cv::Mat& alpha, cv::Mat* carried = nullptr,
               cv::Rect* roi = nullptr) const;
  cv::Mat StartExcess() const;

  const CroppedMasks& reference_;
  int start_;
  const PreparedPhoto& photo_;
  const PhotoOnReference& match_;
  const Timeline& timeline_;
  const PerspectiveTrend& perspective_;
  const AnimateOptions& options_;
  double inner_margin_ = 0;
  cv::Mat start_excess_;
};

/// `image` blurred by a Gaussian of `sigma` (at most 2), inside `box`
/// alone: the same pixels as blurring the whole image, from a part grown by
/// the kernel's reach (a filter on a part of an image treats its edge as the
/// image's edge).
cv::Mat BlurInside(const cv::Mat& image, const cv::Rect& box, double sigma);

}  // namespace cmotion
