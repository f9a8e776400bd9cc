#include "cmotion/segment/silhouettes.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/segment/vibe.h"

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

std::vector<std::string> BackgroundMethodNames() { return {"median", "mog2", "knn", "vibe"}; }

BackgroundMethod BackgroundMethodByName(const std::string& name) {
  if (name == "median") return BackgroundMethod::kMedian;
  if (name == "mog2") return BackgroundMethod::kMog2;
  if (name == "knn") return BackgroundMethod::kKnn;
  if (name == "vibe") return BackgroundMethod::kVibe;
  throw InputError("--method", "'" + name + "' is not one of median, mog2, knn, vibe");
}

std::string BackgroundMethodName(BackgroundMethod method) {
  return BackgroundMethodNames()[static_cast<int>(method)];
}

cv::Mat SuppressShadows(const cv::Mat& mask, const cv::Mat& frame, const cv::Mat& background,
                        const SilhouetteOptions& o) {
  CMOTION_CHECK(mask.type() == CV_8UC1 && frame.type() == CV_8UC3 && background.type() == CV_8UC3 &&
                mask.size() == frame.size() && background.size() == frame.size());
  cv::Mat out = mask.clone();
  if (o.shadow_high <= 0) return out;
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* f = frame.ptr<uchar>(y);
    const uchar* b = background.ptr<uchar>(y);
    uchar* m = out.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!m[x]) continue;
      const double sf = f[3 * x] + f[3 * x + 1] + f[3 * x + 2] + 1.0;
      const double sb = b[3 * x] + b[3 * x + 1] + b[3 * x + 2] + 1.0;
      const double ratio = sf / sb;
      if (ratio < o.shadow_low || ratio > o.shadow_high) continue;
      bool same = true;
      for (int c = 0; c < 3 && same; ++c) {
        same = std::abs(f[3 * x + c] / sf - b[3 * x + c] / sb) <= o.shadow_chroma;
      }
      if (same) m[x] = 0;
    }
  }
  return out;
}

void SilhouetteOptions::Check() const {
  CMOTION_CHECK_GE(median_samples, 1) << "SilhouetteOptions.median_samples";
  CMOTION_CHECK(threshold >= 0) << "SilhouetteOptions.threshold";
  CMOTION_CHECK(open_radius >= 0 && close_radius >= 0) << "SilhouetteOptions radii";
  CMOTION_CHECK(warmup_frames >= 0 && shadow_low >= 0 && shadow_chroma >= 0) << "SilhouetteOptions";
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

struct ForegroundStream::Impl {
  SilhouetteOptions o;
  int frames = 0;
  bool learnt = false;
  std::vector<cv::Mat> kept;  // kMedian: the samples; kVibe: the warm-up frames
  std::vector<int> wanted;    // kMedian: the frames sampled
  cv::Mat background;
  cv::Ptr<cv::BackgroundSubtractor> model;
  std::unique_ptr<Vibe> vibe;

  void FinishLearning() {
    if (learnt) return;
    learnt = true;
    if (o.method == BackgroundMethod::kMedian && background.empty()) {
      CMOTION_CHECK(!kept.empty()) << "ForegroundStream: nothing learnt";
      std::vector<const cv::Mat*> picked;
      for (const cv::Mat& f : kept) picked.push_back(&f);
      background = MedianOf(picked);
    }
    if (o.method == BackgroundMethod::kVibe && !background.empty()) {
      // A clean plate: the model starts from it, and a person who stands
      // still in every frame is still found.
      vibe->Apply(background);
    } else if (o.method == BackgroundMethod::kVibe && !kept.empty()) {
      // Initialized (as published, from a frame's 8-neighbourhoods) from the
      // median of the first frames rather than from the first frame itself,
      // so that the people in it leave no ghost; then warmed up on them.
      std::vector<const cv::Mat*> picked;
      for (const cv::Mat& f : kept) picked.push_back(&f);
      vibe->Apply(MedianOf(picked));
      for (const cv::Mat& f : kept) vibe->Apply(f);
    }
    kept.clear();
  }
};

ForegroundStream::ForegroundStream(const SilhouetteOptions& options, int frames)
    : impl_(std::make_unique<Impl>()) {
  options.Check();
  CMOTION_CHECK_GE(frames, 1);
  impl_->o = options;
  impl_->frames = frames;
  impl_->background = options.background;
  CMOTION_CHECK(options.background.empty() || options.method == BackgroundMethod::kMedian ||
                options.method == BackgroundMethod::kVibe)
      << "SilhouetteOptions.background: for the median and ViBe";
  const int count = std::min(options.median_samples, frames);
  for (int k = 0; k < count; ++k) {
    impl_->wanted.push_back(static_cast<int>(static_cast<long>(k) * frames / count));
  }
  if (options.method == BackgroundMethod::kMog2)
    impl_->model = cv::createBackgroundSubtractorMOG2(500, 16, true);
  else if (options.method == BackgroundMethod::kKnn)
    impl_->model = cv::createBackgroundSubtractorKNN(500, 400, true);
  else if (options.method == BackgroundMethod::kVibe)
    impl_->vibe = std::make_unique<Vibe>();
}

ForegroundStream::~ForegroundStream() = default;

void ForegroundStream::Learn(int k, const cv::Mat& frame) {
  CMOTION_CHECK(!impl_->learnt && frame.type() == CV_8UC3);
  Impl& m = *impl_;
  switch (m.o.method) {
    case BackgroundMethod::kMedian:
      if (m.background.empty() && std::binary_search(m.wanted.begin(), m.wanted.end(), k))
        m.kept.push_back(frame.clone());
      break;
    case BackgroundMethod::kMog2:
    case BackgroundMethod::kKnn: {
      cv::Mat fg;
      m.model->apply(frame, fg);
      break;
    }
    case BackgroundMethod::kVibe:
      if (m.background.empty() && k <= m.o.warmup_frames && k < m.frames)
        m.kept.push_back(frame.clone());
      break;
  }
}

cv::Mat ForegroundStream::Apply(const cv::Mat& frame) {
  Impl& m = *impl_;
  m.FinishLearning();
  CMOTION_CHECK(frame.type() == CV_8UC3);
  switch (m.o.method) {
    case BackgroundMethod::kMedian:
      CMOTION_CHECK(m.background.size() == frame.size());
      return ForegroundAgainst(frame, m.background, m.o);
    case BackgroundMethod::kMog2:
    case BackgroundMethod::kKnn: {
      cv::Mat fg;
      m.model->apply(frame, fg, 0.0);
      return Clean(fg > 200, m.o);  // shadows are 127
    }
    case BackgroundMethod::kVibe: {
      const cv::Mat raw = m.vibe->Apply(frame);
      return Clean(SuppressShadows(raw, frame, m.vibe->BackgroundAt(raw), m.o), m.o);
    }
  }
  return {};
}

std::vector<cv::Mat> ForegroundMasks(const std::vector<cv::Mat>& frames,
                                     const SilhouetteOptions& options) {
  options.Check();
  std::vector<cv::Mat> out;
  if (frames.empty()) return out;
  for (const cv::Mat& f : frames) {
    CMOTION_CHECK(f.type() == CV_8UC3 && f.size() == frames[0].size());
  }
  ForegroundStream stream(options, static_cast<int>(frames.size()));
  for (std::size_t k = 0; k < frames.size(); ++k) stream.Learn(static_cast<int>(k), frames[k]);
  for (const cv::Mat& f : frames) out.push_back(stream.Apply(f));
  return out;
}

}  // namespace cmotion
