#include "cmotion/pipeline/repair/blend.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "cmotion/core/check.h"
#include "cmotion/pipeline/repair/layers.h"

namespace cmotion {

using repair::Alpha;
using repair::Centroid;
using repair::Shifted;
using repair::SignedDistance;

cv::Mat BlendLayers(const cv::Mat& f, const cv::Mat& b, double w) {
  CMOTION_CHECK(f.type() == CV_8UC4 && b.type() == CV_8UC4 && f.size() == b.size());
  // Both moved to their weighted mean centroid first, so that a shape
  // blended with a displaced copy of itself stays whole (the mean of two
  // signed distances apart by more than a shape's width is empty).
  const cv::Point2d cf = Centroid(Alpha(f) > 127), cb = Centroid(Alpha(b) > 127);
  const cv::Point2d c = (1 - w) * cf + w * cb;
  const cv::Mat fs = Shifted(f, c - cf), bs = Shifted(b, c - cb);
  const cv::Mat af = Alpha(fs), ab = Alpha(bs);
  const cv::Mat sdf = (1 - w) * SignedDistance(af) + w * SignedDistance(ab);
  const cv::Mat inside = sdf > 0;
  cv::Mat layer(f.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::Mat uncovered = cv::Mat::zeros(f.size(), CV_8UC1);
  for (int y = 0; y < f.rows; ++y) {
    const cv::Vec4b* pf = fs.ptr<cv::Vec4b>(y);
    const cv::Vec4b* pb = bs.ptr<cv::Vec4b>(y);
    const uchar* in = inside.ptr<uchar>(y);
    cv::Vec4b* po = layer.ptr<cv::Vec4b>(y);
    uchar* un = uncovered.ptr<uchar>(y);
    for (int x = 0; x < f.cols; ++x) {
      if (!in[x]) continue;
      po[x][3] = 255;
      // The colours of the rendering that weighs more wherever it covers,
      // the other's elsewhere: a cross-fade of two renderings whose limbs
      // lie apart shows both limbs, half transparent.
      const bool f_first = w < 0.5;
      const cv::Vec4b& first = f_first ? pf[x] : pb[x];
      const cv::Vec4b& second = f_first ? pb[x] : pf[x];
      const cv::Vec4b* from = first[3] >= 128 ? &first : second[3] >= 128 ? &second : nullptr;
      if (from == nullptr && std::max(first[3], second[3]) > 0)
        from = first[3] >= second[3] ? &first : &second;
      if (from == nullptr) {
        un[x] = 255;
        continue;
      }
      for (int ch = 0; ch < 3; ++ch) po[x][ch] = (*from)[ch];
    }
  }
  // Inside the blended shape but in neither rendering: from around.
  if (cv::countNonZero(uncovered) > 0) {
    cv::Mat bgr, filled;
    cv::cvtColor(layer, bgr, cv::COLOR_BGRA2BGR);
    cv::inpaint(bgr, uncovered, filled, 3, cv::INPAINT_TELEA);
    const cv::Mat alpha = Alpha(layer);
    cv::cvtColor(filled, layer, cv::COLOR_BGR2BGRA);
    cv::insertChannel(alpha, layer, 3);
  }
  return layer;
}

std::vector<cv::Mat> BlendAcrossGap(const std::vector<cv::Mat>& forward,
                                    const std::vector<cv::Mat>& backward) {
  CMOTION_CHECK_EQ(forward.size(), backward.size());
  const int count = static_cast<int>(forward.size());
  std::vector<cv::Mat> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(BlendLayers(forward[k], backward[k], (k + 1.0) / (count + 1)));
  }
  return out;
}

}  // namespace cmotion
