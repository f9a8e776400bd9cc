#include "cmotion/pipeline/carve.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace cmotion {
namespace {

// The width of the run of zeros in row `y` of `keep` that contains x.
int GapWidth(const cv::Mat& keep, int y, int x) {
  int left = x, right = x;
  while (left > 0 && keep.at<uchar>(y, left - 1) == 0) --left;
  while (right + 1 < keep.cols && keep.at<uchar>(y, right + 1) == 0) ++right;
  return keep.at<uchar>(y, x) == 0 ? right - left + 1 : 0;
}

TEST(Carve, SlimmerPhotosGetWiderGapsAndNoHollowEdges) {
  // The render: a block 80 x 100. The carried silhouette: two legs with a
  // 20 px gap between them; on the left it falls 5 px short of the render.
  const cv::Rect roi(0, 0, 120, 140);
  cv::Mat alpha(140, 120, CV_8UC1, cv::Scalar(0));
  alpha(cv::Rect(20, 20, 80, 100)).setTo(255);
  cv::Mat carried(140, 120, CV_8UC1, cv::Scalar(0));
  carried(cv::Rect(25, 20, 25, 100)).setTo(255);
  carried(cv::Rect(70, 20, 30, 100)).setTo(255);
  // Grown by 2 px everywhere: the gap is 16 px wide, the left edge cut 3 px.
  const cv::Mat same = CarveKeep(carried, alpha, roi, 2, 2);
  EXPECT_EQ(GapWidth(same, 70, 60), 16);
  EXPECT_EQ(same.at<uchar>(70, 22), 0);
  EXPECT_EQ(same.at<uchar>(70, 23), 255);
  // A photo 1.5 px slimmer a side than the reference: the gap's sides 1.5 px
  // inside the carried legs, 23 px (within a pixel); the left edge as before.
  const cv::Mat slim = CarveKeep(carried, alpha, roi, 2, -1.5);
  EXPECT_NEAR(GapWidth(slim, 70, 60), 23, 1);
  for (int x = 23; x < 45; ++x) EXPECT_EQ(slim.at<uchar>(70, x), 255) << x;
  // A photo 1 px stouter a side: grown by 3 px, the gap 14 px.
  const cv::Mat stout = CarveKeep(carried, alpha, roi, 2, 3);
  EXPECT_EQ(GapWidth(stout, 70, 60), 14);
}

TEST(Carve, ACutThatSeversALimbIsUndoneUnlessTheReferenceIsInPiecesToo) {
  // A body (a block) with an arm held out to the left; the carried
  // reference has its arm raised, so the carving cuts across the arm's
  // root (a strip at x 38-44) and into the body's side (a notch that parts
  // nothing).
  cv::Mat alpha = cv::Mat::zeros(120, 120, CV_8UC1);
  cv::rectangle(alpha, cv::Rect(45, 20, 40, 90), cv::Scalar(255), cv::FILLED);  // body
  cv::rectangle(alpha, cv::Rect(5, 30, 40, 10), cv::Scalar(255), cv::FILLED);   // arm
  cv::Mat carried = cv::Mat::zeros(alpha.size(), CV_8UC1);
  cv::rectangle(carried, cv::Rect(45, 20, 40, 90), cv::Scalar(255), cv::FILLED);
  cv::rectangle(carried, cv::Rect(35, 0, 10, 30), cv::Scalar(255), cv::FILLED);  // raised
  cv::Mat keep = alpha.clone();
  keep(cv::Rect(38, 25, 7, 20)).setTo(0);  // across the arm's root
  keep(cv::Rect(80, 60, 5, 10)).setTo(0);  // a notch in the body's side
  const cv::Rect roi(0, 0, 120, 120);
  const cv::Mat whole = KeepInOnePiece(keep.clone(), carried, alpha, roi);
  EXPECT_EQ(whole.at<uchar>(35, 40), 255) << "the arm is still severed";
  EXPECT_EQ(whole.at<uchar>(65, 82), 0) << "a cut that parts nothing was undone";
  // A reference in two pieces (its hand apart from the body) allows two.
  cv::Mat apart = carried.clone();
  apart(cv::Rect(35, 0, 10, 30)).setTo(0);
  cv::rectangle(apart, cv::Rect(5, 30, 30, 10), cv::Scalar(255), cv::FILLED);
  const cv::Mat allowed = KeepInOnePiece(keep.clone(), apart, alpha, roi);
  EXPECT_EQ(allowed.at<uchar>(35, 40), 0);
  // Nothing severed: `keep` as it was.
  cv::Mat notch_only = alpha.clone();
  notch_only(cv::Rect(80, 60, 5, 10)).setTo(0);
  EXPECT_EQ(
      cv::norm(KeepInOnePiece(notch_only.clone(), carried, alpha, roi), notch_only, cv::NORM_INF),
      0);
}

TEST(Carve, OnlyTheHolesTheReferenceCoversAreFilled) {
  // The render: a block 80 x 100 with three holes inside (A 10 x 10 at
  // (40, 40), B 10 x 10 at (75, 80), C 30 x 30 at (25, 75), over a
  // tenth of the area) and a notch D open to the outside at the bottom.
  const cv::Rect roi(0, 0, 120, 140);
  cv::Mat alpha(140, 120, CV_8UC1, cv::Scalar(0));
  alpha(cv::Rect(20, 20, 80, 100)).setTo(255);
  alpha(cv::Rect(40, 40, 10, 10)).setTo(0);
  alpha(cv::Rect(75, 80, 10, 10)).setTo(0);
  alpha(cv::Rect(25, 75, 30, 30)).setTo(0);
  alpha(cv::Rect(60, 110, 8, 10)).setTo(0);
  // The carried reference covers the whole block but 6 of B's 10 rows: A,
  // C and D are covered, B only 40%.
  cv::Mat carried(140, 120, CV_8UC1, cv::Scalar(0));
  carried(cv::Rect(20, 20, 80, 100)).setTo(255);
  carried(cv::Rect(75, 84, 10, 6)).setTo(0);
  const cv::Mat holes = HolesTheReferenceCovers(alpha, carried, roi);
  ASSERT_FALSE(holes.empty());
  // A alone: B shows background in the reference, C is too large, D is open.
  EXPECT_EQ(cv::countNonZero(holes), 100);
  EXPECT_EQ(cv::countNonZero(holes(cv::Rect(40, 40, 10, 10))), 100);
  // Where the reference shows background in every hole, there is nothing.
  cv::Mat none = carried.clone();
  none(cv::Rect(40, 40, 10, 10)).setTo(0);
  EXPECT_TRUE(HolesTheReferenceCovers(alpha, none, roi).empty());
  // A render with no hole: nothing.
  cv::Mat whole(140, 120, CV_8UC1, cv::Scalar(0));
  whole(cv::Rect(20, 20, 80, 100)).setTo(255);
  EXPECT_TRUE(HolesTheReferenceCovers(whole, carried, roi).empty());
}

}  // namespace
}  // namespace cmotion
