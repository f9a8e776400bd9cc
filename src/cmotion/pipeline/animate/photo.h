// animate's first stage: the photo prepared (paper Fig. 1's S_1): its
// colours, the person's mask and contour with its shape contexts, and its
// background started (the person's place filled).
#pragma once

#include <future>

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/pipeline/animate/options.h"

namespace cmotion {

/// The photo as the later stages use it.
struct PreparedPhoto {
  cv::Mat image;  // as given: CV_8UC3 or CV_8UC4
  cv::Mat bgr;    // CV_8UC3
  cv::Mat mask;   // CV_8UC1, the person's foreground
  /// S_1 (AnimateOptions::points samples) and its shape contexts.
  Contour contour;
  DescribedContour described;
  /// The frames' background (AnimateOptions::background; empty when
  /// transparent), made beside the next stages when a core is spare.
  std::shared_future<cv::Mat> background;
  cv::Size size() const { return image.size(); }
};

/// The photo `image` (CV_8UC3/4) with foreground `mask` (CV_8UC1, its
/// size) prepared: the background is made on a thread of its own when
/// `threads` > 1 and the canvas cannot grow (a grown canvas pads it),
/// otherwise when it is first waited for.
PreparedPhoto PreparePhoto(const cv::Mat& image, const cv::Mat& mask, const AnimateOptions& options,
                           int threads);

/// The photo with the person removed: the mask dilated by a few pixels (the
/// person's edge blends into the background) and filled from the rest of
/// the photo by the exemplar fill, or, with `smooth`, by OpenCV's Telea
/// inpainting.
cv::Mat InpaintBackground(const cv::Mat& photo_bgr, const cv::Mat& mask, bool smooth = false);

}  // namespace cmotion
