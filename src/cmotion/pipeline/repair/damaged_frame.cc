#include "cmotion/pipeline/repair/damaged_frame.h"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "cmotion/segment/silhouettes.h"

namespace cmotion::repair {
namespace {

// The frame's median difference from the background, per channel (sampled
// every third pixel): a flicker of the light.
cv::Scalar LightShift(const cv::Mat& damaged, const cv::Mat& background) {
  cv::Scalar shift;
  std::vector<int> diffs[3];
  for (int y = 0; y < damaged.rows; y += 3) {
    const cv::Vec3b* d = damaged.ptr<cv::Vec3b>(y);
    const cv::Vec3b* b = background.ptr<cv::Vec3b>(y);
    for (int x = 0; x < damaged.cols; x += 3) {
      for (int c = 0; c < 3; ++c) diffs[c].push_back(int{d[x][c]} - int{b[x][c]});
    }
  }
  for (int c = 0; c < 3; ++c) {
    auto mid = diffs[c].begin() + diffs[c].size() / 2;
    std::nth_element(diffs[c].begin(), mid, diffs[c].end());
    shift[c] = *mid;
  }
  return shift;
}

// The person's region in the damaged frame: the repaired mask and the
// frame's own foreground components (`own`) that touch its neighbourhood
// (`near`) or that the frames beside the gap (`besides`) show nothing at.
cv::Mat PersonRegion(const cv::Mat& own, const cv::Mat& near, const cv::Mat& repaired_mask,
                     const cv::Mat& besides) {
  cv::Mat labels;
  const int count = cv::connectedComponents(own, labels, 8, CV_32S);
  std::vector<bool> touches(count, false), explained(count, false);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const uchar* m = near.ptr<uchar>(y);
    const uchar* b = besides.empty() ? nullptr : besides.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (l[x] > 0 && m[x]) touches[l[x]] = true;
      if (l[x] > 0 && b != nullptr && b[x]) explained[l[x]] = true;
    }
  }
  cv::Mat region = repaired_mask.clone();
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* r = region.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (l[x] > 0 && (touches[l[x]] || !explained[l[x]])) r[x] = 255;
    }
  }
  return region;
}

}  // namespace

cv::Mat BesidesThePerson(const GapContext& c, const cv::Mat& background) {
  cv::Mat out;
  for (const auto* side : {&c.before, &c.after}) {
    if (side->empty()) continue;
    const ClipFrame& f = side->front();
    cv::Mat person, other;
    const int height = std::max(1, cv::boundingRect(f.mask).height);
    cv::dilate(f.mask, person, cv::getStructuringElement(cv::MORPH_ELLIPSE, {15, 15}));
    other = ForegroundAgainst(f.image, background) & ~person;
    const int r = std::max(3, height / 4);
    cv::dilate(other, other, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
    out = out.empty() ? other : (out | other);
  }
  return out;
}

cv::Mat KeepAroundPerson(const cv::Mat& damaged, const cv::Mat& repaired,
                         const cv::Mat& repaired_mask, const cv::Mat& background,
                         const cv::Mat& besides) {
  const cv::Rect box = cv::boundingRect(repaired_mask);
  const int reach = std::max(3, static_cast<int>(0.15 * box.height));
  cv::Mat near;
  cv::dilate(repaired_mask, near,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * reach + 1, 2 * reach + 1}));
  // The frame's own foreground components that touch the person's
  // neighbourhood: the damaged silhouette, torn or not; against the
  // background shifted by the frame's light (a flicker is not foreground).
  const cv::Scalar shift = LightShift(damaged, background);
  cv::Mat shifted;
  cv::add(background, shift, shifted);
  cv::Mat region = PersonRegion(ForegroundAgainst(damaged, shifted), near, repaired_mask, besides);
  cv::dilate(region, region, cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11}));
  cv::Mat alpha;
  region.convertTo(alpha, CV_32F, 1.0 / 255);
  cv::GaussianBlur(alpha, alpha, {0, 0}, 2.0);
  // Inside the region, the repaired frame's background in the frame's own
  // light (shifted as above); the person as repaired.
  cv::Mat out(damaged.size(), CV_8UC3);
  for (int y = 0; y < out.rows; ++y) {
    const float* a = alpha.ptr<float>(y);
    const cv::Vec3b* d = damaged.ptr<cv::Vec3b>(y);
    const cv::Vec3b* r = repaired.ptr<cv::Vec3b>(y);
    const uchar* p = repaired_mask.ptr<uchar>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double inside = p[x] ? r[x][c] : r[x][c] + shift[c];
        const double w = a[x];
        o[x][c] = cv::saturate_cast<uchar>(w * inside + (1 - w) * d[x][c]);
      }
    }
  }
  return out;
}

}  // namespace cmotion::repair
