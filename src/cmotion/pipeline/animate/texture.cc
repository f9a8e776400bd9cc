#include "cmotion/pipeline/animate/texture.h"

#include "cmotion/render/texture.h"

namespace cmotion {

TexturedPerson RenderPerson(const cv::Mat& bgr, const TriangleMesh& mesh, const Points2& vertices,
                            cv::Size size, int supersample, const cv::Mat& start_excess) {
  TextureOptions to;
  to.supersample = supersample;
  TexturedPerson out;
  out.person = start_excess.empty() ? RenderTexture(bgr, mesh, vertices, size, to)
                                    : RenderTexture(bgr, mesh, vertices, size, to, start_excess,
                                                    &out.carried_excess);
  cv::extractChannel(out.person, out.alpha, 3);
  return out;
}

}  // namespace cmotion
