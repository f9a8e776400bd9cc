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

TEST(Silhouettes, MedianBackgroundFindsBothWalkersAndTheTrackFollowsOne) {
  const Scene s = MakeScene(30);
  const std::vector<cv::Mat> fg = ForegroundMasks(s.frames);
  ASSERT_EQ(fg.size(), 30u);
  for (int t = 0; t < 30; ++t) EXPECT_GT(Iou(fg[t], s.truth_a[t] | s.truth_b[t]), 0.95);
  TrackOptions o;
  o.seed = cv::Point(290, 140);  // walker b in frame 0
  const Track b = TrackPerson(fg, o);
  ASSERT_EQ(b.masks.size(), 30u);
  EXPECT_EQ(b.lost_at, -1);
  for (int t = 0; t < 30; ++t) EXPECT_GT(Iou(b.masks[t], s.truth_b[t]), 0.95) << "frame " << t;
  // From frame 10 to 20 only, seeded on walker a.
  o.seed = cv::Point(30 + 80, 60);
  o.first = 10;
  o.last = 20;
  const Track a = TrackPerson(fg, o);
  ASSERT_EQ(a.masks.size(), 11u);
  EXPECT_GT(Iou(a.masks[5], s.truth_a[15]), 0.95);
}

TEST(Silhouettes, TrackEndsWhereThePersonLeaves) {
  Scene s = MakeScene(20);
  std::vector<cv::Mat> fg = ForegroundMasks(s.frames);
  for (int t = 12; t < 20; ++t) fg[t].setTo(0);  // gone from frame 12
  TrackOptions o;
  o.seed = cv::Point(30, 60);
  const Track a = TrackPerson(fg, o);
  EXPECT_EQ(a.masks.size(), 12u);
  EXPECT_EQ(a.lost_at, 12);
}

TEST(Silhouettes, ASeedAwayFromEveryoneIsBadInput) {
  const Scene s = MakeScene(5);
  TrackOptions o;
  o.seed = cv::Point(160, 10);
  EXPECT_THROW(TrackPerson(ForegroundMasks(s.frames), o), InputError);
}

}  // namespace
}  // namespace cmotion
