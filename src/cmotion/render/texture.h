// Texture transfer (paper eq. 14–15): every pixel of each deformed triangle
// mapped back to the photo by barycentric coordinates and sampled
// bilinearly, always from the original photo (one resampling, no chaining).
#pragma once

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/render/mesh.h"

namespace cmotion {

struct TextureOptions {
  /// Samples per pixel side; coverage (alpha) is the fraction of the
  /// supersample grid inside the deformed mesh.
  int supersample = 2;
  void Check() const;
};

/// Renders `photo` (CV_8UC3 or CV_8UC4) carried from `rest` to the vertex
/// positions `deformed` (2 by V) onto a `canvas`-sized CV_8UC4 image with
/// straight (non-premultiplied) alpha. Where the deformed mesh overlaps
/// itself, the triangle whose rest position is farther from the rest
/// centroid is in front (limbs over the torso), decided per sample by
/// interpolated depth, independent of drawing order.
cv::Mat RenderTexture(const cv::Mat& photo, const TriangleMesh& rest, const Points2& deformed,
                      const cv::Size& canvas, const TextureOptions& options = {});

/// RenderTexture, and `carried` (CV_8UC1, the photo's size) carried along
/// with the colours into `carried_out` (CV_8UC1, the canvas's size; 0 where
/// the mesh is not), sampled where they are: an image that moves with the
/// person for the price of one more sample a pixel.
cv::Mat RenderTexture(const cv::Mat& photo, const TriangleMesh& rest, const Points2& deformed,
                      const cv::Size& canvas, const TextureOptions& options, const cv::Mat& carried,
                      cv::Mat* carried_out);

}  // namespace cmotion
