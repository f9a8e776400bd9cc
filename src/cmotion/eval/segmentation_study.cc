#include "cmotion/eval/segmentation_study.h"

#include <algorithm>
#include <chrono>
#include <random>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {

SegmentationVideo MakeSegmentationVideo(const cv::Mat& background,
                                        const SegmentationVideoOptions& o) {
  CMOTION_CHECK(background.type() == CV_8UC3 && !background.empty());
  CMOTION_CHECK(o.frames >= 1 && o.people >= 1);
  const cv::Size size = background.size();
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  // Each person: a body, a depth (ground row and stature), a direction and
  // an entry time.
  struct Walker {
    puppet::Sequence sequence;
    puppet::SequenceOptions options;
    bool leftward = false;
  };
  std::vector<Walker> walkers;
  const std::vector<std::string>& bodies = puppet::BodyPresetNames();
  for (int p = 0; p < o.people; ++p) {
    Walker w;
    const double depth = (p + 0.5 + 0.4 * (unit(rng) - 0.5)) / o.people;  // 0 far, 1 near
    w.options.motion = "walk";
    w.options.body = puppet::BodyPreset(bodies[p % bodies.size()]);
    w.options.frames = o.frames;
    w.options.render.size = size;
    w.options.render.background = puppet::Background::kTransparent;
    w.options.ground_y = size.height * (0.55 + 0.4 * depth);
    w.options.adult_stature_px = size.height * (0.15 + 0.2 * depth);
    // Entering from the side at different times.
    w.options.start_x = -0.05 * size.width - unit(rng) * 0.6 * size.width;
    w.leftward = p % 2 == 1;
    w.sequence = puppet::GenerateSequence(w.options);
    walkers.push_back(std::move(w));
  }
  std::sort(walkers.begin(), walkers.end(), [](const Walker& a, const Walker& b) {
    return a.options.ground_y < b.options.ground_y;  // far ones drawn first
  });
  SegmentationVideo video;
  cv::Mat noise(size, CV_16SC3);
  for (int t = 0; t < o.frames; ++t) {
    cv::Mat frame = background.clone();
    cv::Mat truth = cv::Mat::zeros(size, CV_8UC1);
    std::vector<cv::Mat> images, masks;
    for (const Walker& w : walkers) {
      cv::Mat image, mask;
      puppet::RenderPose(w.sequence.poses[t], w.options.render, &image, &mask);
      if (w.leftward) {
        cv::flip(image, image, 1);
        cv::flip(mask, mask, 1);
      }
      images.push_back(image);
      masks.push_back(mask);
      // The cast shadow: a flat ellipse at the feet, to the right.
      const cv::Rect box = cv::boundingRect(mask);
      if (box.area() == 0) continue;
      cv::Mat shadow = cv::Mat::zeros(size, CV_8UC1);
      cv::ellipse(shadow, cv::Point(box.x + box.width / 2 + box.height / 6, box.br().y),
                  cv::Size(std::max(4, box.width * 2 / 3), std::max(2, box.height / 14)), 0, 0, 360,
                  cv::Scalar(255), cv::FILLED);
      cv::Mat darker;
      frame.convertTo(darker, -1, o.shadow_darkness);
      darker.copyTo(frame, shadow);
    }
    for (std::size_t k = 0; k < images.size(); ++k) {
      cv::Mat bgr;
      cv::cvtColor(images[k], bgr, cv::COLOR_BGRA2BGR);
      bgr.copyTo(frame, masks[k]);
      truth.setTo(255, masks[k]);
    }
    const double gain = 1.0 + (o.light_end - 1.0) * t / std::max(1, o.frames - 1);
    frame.convertTo(frame, CV_16SC3, gain);
    cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(o.noise_sigma));
    frame += noise;
    frame.convertTo(frame, CV_8UC3);
    video.frames.push_back(frame);
    video.truth.push_back(truth);
  }
  return video;
}

std::vector<SegmentationScore> MeasureSegmentation(const SegmentationVideo& video,
                                                   const std::vector<BackgroundMethod>& methods,
                                                   const SilhouetteOptions& options) {
  std::vector<SegmentationScore> out;
  const int n = static_cast<int>(video.frames.size());
  for (BackgroundMethod method : methods) {
    SilhouetteOptions so = options;
    so.method = method;
    std::vector<cv::Mat> masks;
    const auto start = std::chrono::steady_clock::now();
    {
      ForegroundStream stream(so, n);
      for (int k = 0; k < n; ++k) stream.Learn(k, video.frames[k]);
      for (int k = 0; k < n; ++k) masks.push_back(stream.Apply(video.frames[k]));
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    SegmentationScore s;
    s.method = BackgroundMethodName(method);
    double tp = 0, fp = 0, fn = 0;
    for (int k = 0; k < n; ++k) {
      const double a = cv::countNonZero(masks[k] & video.truth[k]);
      const double b = cv::countNonZero(masks[k] & ~video.truth[k]);
      const double c = cv::countNonZero(~masks[k] & video.truth[k]);
      tp += a, fp += b, fn += c;
      if (a + c > 0) s.worst_f = std::min(s.worst_f, 2 * a / (2 * a + b + c));
    }
    s.precision = tp / std::max(1.0, tp + fp);
    s.recall = tp / std::max(1.0, tp + fn);
    s.f_measure = 2 * tp / std::max(1.0, 2 * tp + fp + fn);
    s.frames_per_second = n / seconds;
    out.push_back(s);
  }
  return out;
}

}  // namespace cmotion
