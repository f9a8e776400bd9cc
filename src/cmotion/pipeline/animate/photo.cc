#include "cmotion/pipeline/animate/photo.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/render/fill.h"

namespace cmotion {
namespace {

// The frames' background: `given` (AnimateOptions::background_image) if
// any, else by `mode` from the photo's colours `bgr` and its person `mask`.
cv::Mat MakeBackground(const cv::Mat& bgr, const cv::Mat& mask, BackgroundMode mode,
                       const cv::Scalar& colour, const cv::Mat& given) {
  if (!given.empty()) return given;
  switch (mode) {
    case BackgroundMode::kInpaint:
    case BackgroundMode::kSmooth:
      return InpaintBackground(bgr, mask, mode == BackgroundMode::kSmooth);
    case BackgroundMode::kOriginal:
      return bgr;
    case BackgroundMode::kColour:
      return cv::Mat(bgr.size(), CV_8UC3, colour);
    case BackgroundMode::kTransparent:
      break;
  }
  return {};
}

}  // namespace

cv::Mat InpaintBackground(const cv::Mat& photo_bgr, const cv::Mat& mask, bool smooth) {
  cv::Mat grown, out;
  cv::dilate(mask, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  if (!smooth) return FillHole(photo_bgr, grown);
  cv::inpaint(photo_bgr, grown, out, 5, cv::INPAINT_TELEA);
  return out;
}

PreparedPhoto PreparePhoto(const cv::Mat& image, const cv::Mat& mask, const AnimateOptions& options,
                           int threads) {
  PreparedPhoto photo;
  photo.image = image;
  photo.mask = mask;
  if (image.channels() == 4)
    cv::cvtColor(image, photo.bgr, cv::COLOR_BGRA2BGR);
  else
    photo.bgr = image;
  // The background (the slowest single step before the frames) is made
  // beside the reference's correspondence when there is a core to spare;
  // the same image either way.
  photo.background =
      std::async(threads > 1 && !options.canvas_fit ? std::launch::async : std::launch::deferred,
                 [bgr = photo.bgr, mask, mode = options.background, colour = options.colour,
                  given = options.background_image] {
                   return MakeBackground(bgr, mask, mode, colour, given);
                 })
          .share();
  ContourOptions co;
  co.points = options.points;
  photo.contour = ExtractContour(mask, co, "photo mask");
  photo.described = Describe(photo.contour, CorrespondenceOptions{});
  return photo;
}

}  // namespace cmotion
