// animate's holes: the render's holes that the carried reference covers
// (HolesTheReferenceCovers, pipeline/carve.h) made whole.
#pragma once

#include <opencv2/core.hpp>

namespace cmotion {

/// The render `person` (BGRA, straight alpha; the same alpha also in
/// `alpha`) made whole in `holes` (255, inside `box`): covered there and a
/// pixel around, the colours inpainted from the person's own around them.
/// Both alphas stay the same.
void FillHoles(const cv::Mat& holes, const cv::Rect& box, cv::Mat* person, cv::Mat* alpha);

}  // namespace cmotion
