#include "cmotion/pipeline/animate/canvas.h"

#include <cmath>
#include <string>

#include "cmotion/core/error.h"

namespace cmotion {

CanvasPadding FitCanvas(const PhotoOnReference& match, const Timeline& timeline, cv::Size size) {
  cv::Rect2d extent(0, 0, size.width, size.height);
  for (int t = 0; t < timeline.size(); ++t) {
    const Points2 p = SynthesizeFrame(match, timeline, t);
    if (p.cols() == 0) continue;
    const Eigen::Vector2d lo = p.rowwise().minCoeff(), hi = p.rowwise().maxCoeff();
    extent |= cv::Rect2d(lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y());
  }
  constexpr int kMargin = 4;
  const auto grow = [](double beyond) {
    return beyond > 0 ? static_cast<int>(std::ceil(beyond)) + kMargin : 0;
  };
  CanvasPadding padding;
  padding.left = grow(-extent.x);
  padding.top = grow(-extent.y);
  padding.right = grow(extent.br().x - size.width);
  padding.bottom = grow(extent.br().y - size.height);
  constexpr int kMostSide = 8192;
  if (padding.grows() && (size.width + padding.left + padding.right > kMostSide ||
                          size.height + padding.top + padding.bottom > kMostSide)) {
    throw InputError("--canvas", "the frames would need a canvas over " +
                                     std::to_string(kMostSide) +
                                     " pixels a side (--travel 0 keeps the person in place)");
  }
  return padding;
}

PaddedPhoto PadPhoto(const PreparedPhoto& photo, const CanvasPadding& padding,
                     const AnimateOptions& options) {
  const int top = padding.top, bottom = padding.bottom, left = padding.left, right = padding.right;
  PaddedPhoto padded;
  padded.options = options;
  padded.options.canvas_fit = false;
  cv::copyMakeBorder(photo.image, padded.image, top, bottom, left, right, cv::BORDER_REFLECT);
  cv::copyMakeBorder(photo.mask, padded.mask, top, bottom, left, right, cv::BORDER_CONSTANT,
                     cv::Scalar(0));
  const cv::Mat background = photo.background.get();
  if (!background.empty()) {
    // The background (the person's place filled) mirrored out to the new
    // edges; a colour stays a colour.
    cv::copyMakeBorder(
        background, padded.options.background_image, top, bottom, left, right,
        options.background == BackgroundMode::kColour ? cv::BORDER_CONSTANT : cv::BORDER_REFLECT,
        options.colour);
  }
  return padded;
}

}  // namespace cmotion
