// animate's texture (paper eq. 14-15): the photo carried onto each frame's
// deformed mesh, with what the start frame leaves out of it.
#pragma once

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/render/mesh.h"

namespace cmotion {

/// One frame's render.
struct TexturedPerson {
  cv::Mat person;          // CV_8UC4, straight alpha
  cv::Mat alpha;           // its alpha, CV_8UC1
  cv::Mat carried_excess;  // the start excess carried along (empty without one)
};

/// The photo's colours `bgr` on `mesh` moved to `vertices`, on a picture of
/// `size`, `supersample` samples a pixel side; `start_excess` (may be
/// empty: CV_8UC1, the photo's size) carried with them.
TexturedPerson RenderPerson(const cv::Mat& bgr, const TriangleMesh& mesh, const Points2& vertices,
                            cv::Size size, int supersample, const cv::Mat& start_excess);

}  // namespace cmotion
