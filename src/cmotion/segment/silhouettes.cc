#include "cmotion/segment/silhouettes.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion {
namespace {

cv::Mat Disc(int r) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
}

cv::Mat MedianOf(const std::vector<const cv::Mat*>& picked) {
  const int count = static_cast<int>(picked.size());
  const cv::Size size = picked[0]->size();
  cv::Mat bg(size, CV_8UC3);
  std::vector<uchar> v(count);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < count; ++k) v[k] = picked[k]->ptr<uchar>(y)[3 * x + c];
        std::nth_element(v.begin(), v.begin() + count / 2, v.end());
        bg.ptr<uchar>(y)[3 * x + c] = v[count / 2];
      }
    }
  }
  return bg;
}

cv::Mat MedianBackground(const std::vector<cv::Mat>& frames, int samples) {
  const int count = std::min<int>(samples, static_cast<int>(frames.size()));
  std::vector<const cv::Mat*> picked;
  for (int k = 0; k < count; ++k) picked.push_back(&frames[k * frames.size() / count]);
  return MedianOf(picked);
}

// The median of a CV_8UC1 image's values (the element at total / 2 in
// sorted order), from its histogram.
int MedianValue(const cv::Mat& image) {
  std::array<long, 256> counts{};
  for (int y = 0; y < image.rows; ++y) {
    const uchar* row = image.ptr<uchar>(y);
    for (int x = 0; x < image.cols; ++x) ++counts[row[x]];
  }
  const long rank = static_cast<long>(image.total()) / 2;
  long below = 0;
  for (int v = 0; v < 256; ++v) {
    below += counts[v];
    if (below > rank) return v;
  }
  return 255;
}

cv::Mat Clean(const cv::Mat& mask, const SilhouetteOptions& o) {
  cv::Mat out = mask;
  if (o.open_radius > 0) cv::morphologyEx(out, out, cv::MORPH_OPEN, Disc(o.open_radius));
  if (o.close_radius > 0) cv::morphologyEx(out, out, cv::MORPH_CLOSE, Disc(o.close_radius));
  return out;
}

}  // namespace

void SilhouetteOptions::Check() const {
  CMOTION_CHECK_GE(median_samples, 1) << "SilhouetteOptions.median_samples";
  CMOTION_CHECK(threshold >= 0) << "SilhouetteOptions.threshold";
  CMOTION_CHECK(open_radius >= 0 && close_radius >= 0) << "SilhouetteOptions radii";
}

void TrackOptions::Check() const {
  CMOTION_CHECK_GE(first, 0) << "TrackOptions.first";
  CMOTION_CHECK(min_area >= 1 && max_jump > 0) << "TrackOptions";
}

cv::Mat MedianImage(const std::vector<cv::Mat>& frames) {
  CMOTION_CHECK(!frames.empty());
  std::vector<const cv::Mat*> picked;
  for (const cv::Mat& f : frames) {
    CMOTION_CHECK(f.type() == CV_8UC3 && f.size() == frames[0].size());
    picked.push_back(&f);
  }
  return MedianOf(picked);
}

cv::Mat ForegroundAgainst(const cv::Mat& frame, const cv::Mat& background,
                          const SilhouetteOptions& options) {
  options.Check();
  CMOTION_CHECK(frame.type() == CV_8UC3 && background.type() == CV_8UC3 &&
                frame.size() == background.size());
  cv::Mat diff, channels[3], d;
  cv::absdiff(frame, background, diff);
  cv::split(diff, channels);
  cv::max(channels[0], channels[1], d);
  cv::max(d, channels[2], d);
  double limit = options.threshold;
  if (limit <= 0) {
    // The median difference is the background's noise (most pixels are
    // background); 1.4826 × median absolute deviation ≈ σ.
    limit = std::max(15.0, 5 * 1.4826 * MedianValue(d));
  }
  return Clean(d > limit, options);
}

cv::Mat LargestComponent(const cv::Mat& mask) {
  CMOTION_CHECK(mask.type() == CV_8UC1);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask > 127, labels, stats, centroids, 8);
  int best = 0;
  for (int k = 1; k < n; ++k) {
    if (best == 0 || stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
      best = k;
  }
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  if (best == 0) return out;
  out.setTo(255, labels == best);
  // Holes: the background not reachable from the border.
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(out.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(out, outer, -1, cv::Scalar(255), cv::FILLED);
  return out;
}

std::vector<cv::Mat> ForegroundMasks(const std::vector<cv::Mat>& frames,
                                     const SilhouetteOptions& options) {
  options.Check();
  std::vector<cv::Mat> out;
  if (frames.empty()) return out;
  for (const cv::Mat& f : frames) {
    CMOTION_CHECK(f.type() == CV_8UC3 && f.size() == frames[0].size());
  }
  if (options.method == BackgroundMethod::kMedian) {
    const cv::Mat bg = MedianBackground(frames, options.median_samples);
    for (const cv::Mat& f : frames) out.push_back(ForegroundAgainst(f, bg, options));
    return out;
  }
  cv::Ptr<cv::BackgroundSubtractor> model;
  if (options.method == BackgroundMethod::kMog2)
    model = cv::createBackgroundSubtractorMOG2(500, 16, true);
  else
    model = cv::createBackgroundSubtractorKNN(500, 400, true);
  // The model learns from the whole video first, then classifies every
  // frame with learning off (so the first frames are not all foreground).
  cv::Mat fg;
  for (const cv::Mat& f : frames) model->apply(f, fg);
  for (const cv::Mat& f : frames) {
    model->apply(f, fg, 0.0);
    out.push_back(Clean(fg > 200, options));  // shadows are 127
  }
  return out;
}

Track TrackPerson(const std::vector<cv::Mat>& foreground, const TrackOptions& options) {
  options.Check();
  const int frames = static_cast<int>(foreground.size());
  const int last = options.last < 0 ? frames - 1 : options.last;
  if (options.first >= frames) {
    throw InputError("--from",
                     "frame " + std::to_string(options.first) + " of " + std::to_string(frames));
  }
  if (last < options.first || last >= frames) {
    throw InputError("--to", "frame " + std::to_string(last) + " is outside " +
                                 std::to_string(options.first) + ".." + std::to_string(frames - 1));
  }
  Track track;
  track.first = options.first;
  cv::Mat previous;
  cv::Point2d centre(options.seed.x, options.seed.y);
  for (int t = options.first; t <= last; ++t) {
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(foreground[t], labels, stats, centroids, 8);
    int best = -1;
    double best_score = 0;
    // Each component's overlap with the previous mask (grown), in one pass.
    std::vector<int> overlaps(count, 0);
    if (!previous.empty()) {
      cv::Mat grown;
      cv::dilate(previous, grown, Disc(5));
      for (int y = 0; y < labels.rows; ++y) {
        const int* l = labels.ptr<int>(y);
        const uchar* g = grown.ptr<uchar>(y);
        for (int x = 0; x < labels.cols; ++x) {
          if (g[x]) ++overlaps[l[x]];
        }
      }
    }
    for (int c = 1; c < count; ++c) {
      if (stats.at<int>(c, cv::CC_STAT_AREA) < options.min_area) continue;
      const cv::Point2d at(centroids.at<double>(c, 0), centroids.at<double>(c, 1));
      double score = 0;
      if (previous.empty()) {
        // The first frame: the component under the seed, else the nearest.
        const bool under = options.seed.inside(cv::Rect(0, 0, labels.cols, labels.rows)) &&
                           labels.at<int>(options.seed) == c;
        const double jump = cv::norm(at - centre);
        if (!under && jump > options.max_jump) continue;
        score = under ? 1e9 : 1.0 / (1.0 + jump);
      } else {
        const double overlap = overlaps[c];
        const double jump = cv::norm(at - centre);
        if (overlap == 0 && jump > options.max_jump) continue;
        score = overlap > 0 ? 1e3 + overlap : 1.0 / (1.0 + jump);
      }
      if (score > best_score) best_score = score, best = c;
    }
    if (best < 0) {
      if (previous.empty()) {
        throw InputError("--track", "no person near " + std::to_string(options.seed.x) + "," +
                                        std::to_string(options.seed.y) + " in frame " +
                                        std::to_string(t));
      }
      track.lost_at = t;
      break;
    }
    cv::Mat mask = labels == best;
    track.masks.push_back(mask);
    previous = mask;
    centre = cv::Point2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
  }
  return track;
}

}  // namespace cmotion
