#include "cmotion/pipeline/carve.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace cmotion
