#include "cmotion/segment/silhouettes.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"

namespace cmotion {
namespace {

// A static textured scene with two walkers (ellipses) crossing it: one
// moving right along y = 60, one moving left along y = 140.
struct Scene {
  std::vector<cv::Mat> frames, truth_a, truth_b;
};

Scene MakeScene(int frames) {
  std::mt19937 rng(3);
  cv::Mat bg(200, 320, CV_8UC3);
  cv::randu(bg, cv::Scalar(60, 60, 60), cv::Scalar(120, 120, 120));
  cv::GaussianBlur(bg, bg, cv::Size(0, 0), 1.5);
  Scene s;
  for (int t = 0; t < frames; ++t) {
    cv::Mat f = bg.clone(), a = cv::Mat::zeros(bg.size(), CV_8UC1), b = a.clone();
    const cv::Point ca(30 + 8 * t, 60), cb(290 - 8 * t, 140);
    cv::ellipse(a, ca, cv::Size(10, 25), 0, 0, 360, cv::Scalar(255), -1);
    cv::ellipse(b, cb, cv::Size(10, 25), 0, 0, 360, cv::Scalar(255), -1);
    f.setTo(cv::Scalar(200, 40, 40), a);
    f.setTo(cv::Scalar(40, 200, 40), b);
    s.frames.push_back(f);
    s.truth_a.push_back(a);
    s.truth_b.push_back(b);
  }
  return s;
}

double Iou(const cv::Mat& p, const cv::Mat& t) {
  return static_cast<double>(cv::countNonZero(p & t)) / cv::countNonZero(p | t);
}

TEST(Silhouettes, EveryBackgroundModelFindsBothWalkers) {
  const Scene s = MakeScene(30);
  for (BackgroundMethod m : {BackgroundMethod::kMedian, BackgroundMethod::kMog2,
                             BackgroundMethod::kKnn, BackgroundMethod::kVibe}) {
    SilhouetteOptions o;
    o.method = m;
    const std::vector<cv::Mat> fg = ForegroundMasks(s.frames, o);
    ASSERT_EQ(fg.size(), 30u);
    // The median and ViBe find both on every frame (IoU 0.97-1.0). MOG2
    // and KNN, which learn the whole clip before they classify, take the
    // walkers' first places for background (a pixel covered in a tenth of
    // the frames is one of their mixture's background modes): MOG2's IoU
    // is 0 at frame 0 and rises above 0.9 by frame 6; KNN's lies between
    // 0.87 and 0.92 from frame 10 on.
    const bool learns_all = m == BackgroundMethod::kMog2 || m == BackgroundMethod::kKnn;
    for (int t = learns_all ? 10 : 0; t < 30; ++t) {
      EXPECT_GT(Iou(fg[t], s.truth_a[t] | s.truth_b[t]), m == BackgroundMethod::kKnn ? 0.85 : 0.9)
          << BackgroundMethodName(m) << " frame " << t;
    }
  }
}

TEST(Silhouettes, MethodNamesRoundTripAndAnUnknownOneIsBadInput) {
  for (const std::string& name : BackgroundMethodNames()) {
    EXPECT_EQ(BackgroundMethodName(BackgroundMethodByName(name)), name);
  }
  EXPECT_THROW(BackgroundMethodByName("vibes"), InputError);
}

TEST(Silhouettes, AGivenBackgroundIsUsedAsItIs) {
  const Scene s = MakeScene(10);
  SilhouetteOptions o;
  o.background = s.frames[0];  // walkers and all: they vanish from frame 0's mask
  const std::vector<cv::Mat> fg = ForegroundMasks(s.frames, o);
  EXPECT_EQ(cv::countNonZero(fg[0]), 0);
  EXPECT_GT(cv::countNonZero(fg[5]), 0);
}

TEST(Silhouettes, ACleanPlateFindsAPersonWhoStandsStill) {
  cv::Mat bg(120, 160, CV_8UC3);
  cv::randu(bg, cv::Scalar(60, 60, 60), cv::Scalar(120, 120, 120));
  cv::GaussianBlur(bg, bg, cv::Size(0, 0), 1.5);
  cv::Mat truth = cv::Mat::zeros(bg.size(), CV_8UC1);
  cv::ellipse(truth, cv::Point(80, 60), cv::Size(10, 30), 0, 0, 360, cv::Scalar(255), -1);
  cv::Mat frame = bg.clone();
  frame.setTo(cv::Scalar(200, 40, 40), truth);
  const std::vector<cv::Mat> frames(12, frame);
  for (BackgroundMethod m : {BackgroundMethod::kMedian, BackgroundMethod::kVibe}) {
    SilhouetteOptions o;
    o.method = m;
    // Learnt from the frames, the person is the background.
    EXPECT_EQ(cv::countNonZero(ForegroundMasks(frames, o)[6]), 0) << BackgroundMethodName(m);
    o.background = bg;
    EXPECT_GT(Iou(ForegroundMasks(frames, o)[6], truth), 0.95) << BackgroundMethodName(m);
  }
}

TEST(Silhouettes, ShadowsOfTheBackgroundsColourAreRemovedAndDarkClothesKept) {
  cv::Mat bg(20, 20, CV_8UC3, cv::Scalar(100, 120, 140));
  cv::Mat frame = bg.clone();
  frame(cv::Rect(0, 0, 10, 20)).setTo(cv::Scalar(70, 84, 98));   // 0.7 of it: a shadow
  frame(cv::Rect(10, 0, 10, 20)).setTo(cv::Scalar(90, 60, 40));  // another colour
  const cv::Mat mask(20, 20, CV_8UC1, cv::Scalar(255));
  const cv::Mat out = SuppressShadows(mask, frame, bg, SilhouetteOptions());
  EXPECT_EQ(cv::countNonZero(out(cv::Rect(0, 0, 10, 20))), 0);
  EXPECT_EQ(cv::countNonZero(out(cv::Rect(10, 0, 10, 20))), 200);
}

}  // namespace
}  // namespace cmotion
