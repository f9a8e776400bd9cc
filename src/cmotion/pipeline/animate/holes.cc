#include "cmotion/pipeline/animate/holes.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace cmotion {

void FillHoles(const cv::Mat& holes, const cv::Rect& box, cv::Mat* person, cv::Mat* alpha) {
  cv::Mat grown;
  cv::dilate(holes(box), grown, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::Mat colours, filled;
  cv::cvtColor((*person)(box), colours, cv::COLOR_BGRA2BGR);
  cv::inpaint(colours, grown, filled, 3, cv::INPAINT_TELEA);
  cv::Mat inside = (*person)(box);
  cv::cvtColor(filled, colours, cv::COLOR_BGR2BGRA);
  colours.copyTo(inside, grown);  // opaque there: BGR2BGRA's alpha is 255
  (*alpha)(box).setTo(255, grown);
}

}  // namespace cmotion
