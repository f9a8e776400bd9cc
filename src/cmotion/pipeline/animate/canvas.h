// animate's canvas (--canvas fit): the frames' picture grown so that every
// frame holds the whole person, the photo padded on the sides the motion
// goes past (its background mirrored out to the new edges).
#pragma once

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/photo.h"
#include "cmotion/pipeline/animate/synthesis.h"
#include "cmotion/pipeline/animate/timing.h"

namespace cmotion {

/// Pixels added on each side of the photo.
struct CanvasPadding {
  int left = 0, top = 0, right = 0, bottom = 0;
  bool grows() const { return left + top + right + bottom > 0; }
  /// Where the photo's top-left corner is on the grown canvas.
  cv::Point offset() const { return {left, top}; }
};

/// The padding that holds every frame's synthesized contour (and 4 px)
/// on a photo of `size`; none when the photo already holds them. Throws
/// InputError when a side would pass 8192 px.
CanvasPadding FitCanvas(const PhotoOnReference& match, const Timeline& timeline, cv::Size size);

/// The photo padded: its image (mirrored), its mask (with 0) and the
/// options the run goes on with on the grown canvas: the padded background
/// (a colour stays a colour) as AnimateOptions::background_image, the
/// canvas no longer to be fitted.
struct PaddedPhoto {
  cv::Mat image, mask;
  AnimateOptions options;
};
PaddedPhoto PadPhoto(const PreparedPhoto& photo, const CanvasPadding& padding,
                     const AnimateOptions& options);

}  // namespace cmotion
