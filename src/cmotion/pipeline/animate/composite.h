// animate's composite: each frame's person over the background (or alone,
// transparent), with the mesh drawn over it when asked.
#pragma once

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/photo.h"

namespace cmotion {

struct AnimateTimings;

/// The background the frames are composited over.
struct Backdrop {
  cv::Mat bgr;   // CV_8UC3 (empty: transparent)
  cv::Mat bgra;  // the same, CV_8UC4
};

/// The photo's background once it is made (PreparedPhoto::background);
/// `timings` gets the wait.
Backdrop WaitForBackdrop(const PreparedPhoto& photo, AnimateTimings* timings);

/// The frame (CV_8UC4): `person` (BGRA, straight alpha) over `backdrop`
/// inside `box` (its bounding box), or `person` itself when the background
/// is transparent.
cv::Mat Composite(const cv::Mat& person, const cv::Rect& box, const Backdrop& backdrop,
                  const AnimateOptions& options);

}  // namespace cmotion
