#include "cmotion/pipeline/animate.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace cmotion {
namespace {

// A 120 px tall arch: a bar 25 px thick on two legs `leg` px wide, its
// outer sides 80 px apart.
cv::Mat Arch(int leg) {
  cv::Mat m(170, 140, CV_8UC1, cv::Scalar(0));
  m(cv::Rect(30, 20, 80, 25)).setTo(255);
  m(cv::Rect(30, 45, leg, 95)).setTo(255);
  m(cv::Rect(110 - leg, 45, leg, 95)).setTo(255);
  return m;
}

double InnerMargin(int photo_leg, double gain) {
  const std::vector<cv::Mat> reference(3, Arch(12));
  const cv::Mat photo_mask = Arch(photo_leg);
  const cv::Mat photo(photo_mask.size(), CV_8UC3, cv::Scalar(90, 120, 150));
  AnimateOptions options;
  options.carve_width_gain = gain;
  return Animate(photo, photo_mask, reference, {}, options, {}).carve_inner_margin;
}

TEST(Animate, CarvingMarginFollowsTheLimbWidthDifference) {
  // Legs 12 px wide on the reference: a photo with 6 px legs leaves gaps 3 px
  // wider on each side; one with 18 px legs would leave them 3 px narrower,
  // but gaps are not narrowed. (Parts wider than a sixth of the photo's
  // height, 20 px here, are not limbs.)
  const double margin = AnimateOptions{}.carve_margin, gain = AnimateOptions{}.carve_width_gain;
  EXPECT_NEAR(InnerMargin(12, gain), margin, 0.4);
  EXPECT_NEAR(InnerMargin(6, gain), margin - gain * 3, 0.75);
  EXPECT_DOUBLE_EQ(InnerMargin(18, gain), margin);
  EXPECT_DOUBLE_EQ(InnerMargin(6, 0), margin);
}

}  // namespace
}  // namespace cmotion
