#include "cmotion/segment/vibe.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace cmotion {
namespace {

cv::Mat NoisyScene(const cv::Mat& base, std::mt19937& rng, double sigma) {
  cv::Mat noise(base.size(), CV_16SC3), f;
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(sigma));
  base.convertTo(f, CV_16SC3);
  f += noise;
  f.convertTo(f, CV_8UC3);
  (void)rng;
  return f;
}

TEST(Vibe, ClassifiesByThePublishedCountOfItsSamples) {
  // With no updates (φ huge), Apply's mask is the brute-force count over
  // the model: foreground where fewer than #min samples lie within R.
  cv::Mat base(60, 90, CV_8UC3);
  cv::randu(base, cv::Scalar::all(40), cv::Scalar::all(200));
  cv::GaussianBlur(base, base, cv::Size(0, 0), 2);
  VibeOptions o;
  o.subsampling = 1 << 30;
  Vibe vibe(o);
  std::mt19937 rng(1);
  vibe.Apply(base);
  const cv::Mat frame = NoisyScene(base, rng, 12);
  const cv::Mat mask = vibe.Apply(frame);
  int foreground = 0;
  for (int y = 0; y < base.rows; ++y) {
    for (int x = 0; x < base.cols; ++x) {
      const cv::Vec3b p = frame.at<cv::Vec3b>(y, x);
      int matches = 0;
      for (int k = 0; k < o.samples; ++k) {
        const cv::Vec3b s = vibe.Sample(k, cv::Point(x, y));
        int d2 = 0;
        for (int c = 0; c < 3; ++c) d2 += (p[c] - s[c]) * (p[c] - s[c]);
        matches += d2 < o.radius * o.radius;
      }
      const bool fg = matches < o.min_matches;
      foreground += fg;
      ASSERT_EQ(mask.at<uchar>(y, x), fg ? 255 : 0) << x << "," << y;
    }
  }
  // Noise of σ = 12 makes both outcomes common, so the check means something.
  EXPECT_GT(foreground, 50);
  EXPECT_LT(foreground, 60 * 90 - 50);
}

TEST(Vibe, TheFirstFrameInitializesFromItsNeighbourhoods) {
  cv::Mat base(30, 40, CV_8UC3);
  cv::randu(base, cv::Scalar::all(0), cv::Scalar::all(255));
  Vibe vibe;
  EXPECT_EQ(cv::countNonZero(vibe.Apply(base)), 0);
  ASSERT_TRUE(vibe.initialized());
  // Every sample is one of the pixel's 8 neighbours' values (clamped at the
  // border), never another.
  for (int y = 0; y < base.rows; ++y) {
    for (int x = 0; x < base.cols; ++x) {
      for (int k = 0; k < VibeOptions().samples; ++k) {
        const cv::Vec3b s = vibe.Sample(k, cv::Point(x, y));
        bool found = false;
        for (int dy = -1; dy <= 1 && !found; ++dy) {
          for (int dx = -1; dx <= 1 && !found; ++dx) {
            const int nx = std::clamp(x + dx, 0, base.cols - 1);
            const int ny = std::clamp(y + dy, 0, base.rows - 1);
            found = base.at<cv::Vec3b>(ny, nx) == s;
          }
        }
        ASSERT_TRUE(found) << x << "," << y << " sample " << k;
      }
    }
  }
}

TEST(Vibe, FindsAMovingPersonAndLetsAGhostDissolve) {
  std::mt19937 rng(5);
  cv::Mat base(120, 160, CV_8UC3);
  cv::randu(base, cv::Scalar::all(90), cv::Scalar::all(130));
  cv::GaussianBlur(base, base, cv::Size(0, 0), 3);
  // A person stands at x = 30 in the first frame (the model's), then walks.
  Vibe vibe;
  double iou_sum = 0;
  int ghost_first = -1, ghost_last = -1;
  for (int t = 0; t < 400; ++t) {
    cv::Mat f = NoisyScene(base, rng, 3);
    cv::Mat truth = cv::Mat::zeros(base.size(), CV_8UC1);
    const int phase = (3 * t) % 200;  // back and forth between 40 and 140, 3 px a frame
    const int x = t == 0 ? 30 : 40 + (phase < 100 ? phase : 200 - phase);
    cv::rectangle(truth, cv::Rect(x - 6, 40, 12, 40), cv::Scalar(255), -1);
    f.setTo(cv::Scalar(30, 160, 220), truth);
    const cv::Mat m = vibe.Apply(f);
    const int ghost =
        cv::countNonZero(m(cv::Rect(24, 40, 12, 40)) & ~truth(cv::Rect(24, 40, 12, 40)));
    if (t == 30) ghost_first = ghost;
    if (t == 399) ghost_last = ghost;
    if (t >= 1 && t < 200) {  // away from the ghost's place
      const cv::Rect walk(37, 0, 123, 120);
      iou_sum += static_cast<double>(cv::countNonZero(m(walk) & truth(walk))) /
                 cv::countNonZero(m(walk) | truth(walk));
    }
  }
  EXPECT_GT(iou_sum / 199, 0.85);
  // The ghost the person left where the model first saw them (480 pixels)
  // is eaten away by the spatial propagation.
  EXPECT_GT(ghost_first, 200);
  EXPECT_LT(ghost_last, ghost_first / 4);
}

}  // namespace
}  // namespace cmotion
