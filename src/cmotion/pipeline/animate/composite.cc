#include "cmotion/pipeline/animate/composite.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "cmotion/io/image_io.h"
#include "cmotion/pipeline/animate/result.h"

namespace cmotion {

Backdrop WaitForBackdrop(const PreparedPhoto& photo, AnimateTimings* timings) {
  const auto t0 = std::chrono::steady_clock::now();
  Backdrop backdrop;
  backdrop.bgr = photo.background.get();
  if (!backdrop.bgr.empty()) cv::cvtColor(backdrop.bgr, backdrop.bgra, cv::COLOR_BGR2BGRA);
  timings->background =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return backdrop;
}

cv::Mat Composite(const cv::Mat& person, const cv::Rect& box, const Backdrop& backdrop,
                  const AnimateOptions& options) {
  if (options.background == BackgroundMode::kTransparent) return person;
  cv::Mat frame = backdrop.bgra.clone();
  if (box.area() > 0) {
    cv::Mat inside = frame(box);
    cv::cvtColor(CompositeOver(person(box), backdrop.bgr(box)), inside, cv::COLOR_BGR2BGRA);
  }
  return frame;
}

}  // namespace cmotion
