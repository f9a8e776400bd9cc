#include "cmotion/pipeline/repair/find_missing.h"

#include <gtest/gtest.h>

namespace cmotion::repair {
namespace {

TEST(GapsOf, RunsOfMissingFramesInOrder) {
  const std::vector<FrameSpan> gaps = GapsOf({true, false, false, true, true, true, false, true});
  ASSERT_EQ(gaps.size(), 3u);
  EXPECT_EQ(gaps[0], (FrameSpan{0, 0}));
  EXPECT_EQ(gaps[1], (FrameSpan{3, 5}));
  EXPECT_EQ(gaps[2], (FrameSpan{7, 7}));
  EXPECT_TRUE(GapsOf({false, false}).empty());
}

TEST(IsBlank, BlackAndFlatFramesAreBlankAPictureIsNot) {
  const ClipRepairOptions o;
  EXPECT_TRUE(IsBlank(cv::Mat(20, 20, CV_8UC3, cv::Scalar::all(3)), o));
  EXPECT_TRUE(IsBlank(cv::Mat(20, 20, CV_8UC3, cv::Scalar(200, 100, 50)), o)) << "one colour";
  cv::Mat picture(20, 20, CV_8UC3, cv::Scalar::all(0));
  cv::randu(picture, cv::Scalar::all(0), cv::Scalar::all(255));
  EXPECT_FALSE(IsBlank(picture, o));
  cv::Mat dark(20, 20, CV_8UC3);
  cv::randu(dark, cv::Scalar::all(0), cv::Scalar::all(24));  // mean 12, spread about 7
  EXPECT_FALSE(IsBlank(dark, o)) << "dark but not flat";
}

}  // namespace
}  // namespace cmotion::repair
