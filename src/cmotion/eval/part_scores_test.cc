#include "cmotion/eval/part_scores.h"

#include <gtest/gtest.h>

namespace cmotion {
namespace {

// 40 x 30 frames: the top 15 rows are part 0, the bottom 15 part 1.
const cv::Size kSize(40, 30);

cv::Mat TwoParts() {
  cv::Mat labels(kSize, CV_8UC1, cv::Scalar(1));
  labels(cv::Rect(0, 15, 40, 15)).setTo(2);
  return labels;
}

cv::Mat Uniform(cv::Scalar colour) { return cv::Mat(kSize, CV_8UC3, colour); }

// The left 30 columns covered.
cv::Mat LeftCovered() {
  cv::Mat mask(kSize, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, 30, 30)).setTo(255);
  return mask;
}

TEST(PartScores, UncoveredPixelsAreCountedPerPart) {
  // A colour 30 levels off is within the tolerance: only the cover counts.
  const auto c = CountPartsDrawn(Uniform({130, 130, 130}), LeftCovered(), Uniform({100, 100, 100}),
                                 TwoParts(), 2);
  ASSERT_EQ(c.size(), 2u);
  for (const PartCounts& p : c) {
    EXPECT_EQ(p.truth, 15 * 40);
    EXPECT_EQ(p.uncovered, 15 * 10);
    EXPECT_EQ(p.miscoloured, 0);
    EXPECT_DOUBLE_EQ(p.WrongShare(), 0.25);
  }
}

TEST(PartScores, CoveredPixelsOffByMoreThanTheToleranceAreMiscoloured) {
  const auto c = CountPartsDrawn(Uniform({150, 150, 150}), LeftCovered(), Uniform({100, 100, 100}),
                                 TwoParts(), 2);
  EXPECT_EQ(c[0].uncovered, 150);
  EXPECT_EQ(c[0].miscoloured, 15 * 30);
  EXPECT_DOUBLE_EQ(c[0].UncoveredShare(), 0.25);
  EXPECT_DOUBLE_EQ(c[0].MiscolouredShare(), 0.75);
  EXPECT_DOUBLE_EQ(c[0].WrongShare(), 1.0);
}

TEST(PartScores, TheToleranceIsOnTheMeanOverTheChannels) {
  const cv::Mat all(kSize, CV_8UC1, cv::Scalar(255));
  // One channel 120 off: mean 40, not above the tolerance; 121: above.
  const auto at =
      CountPartsDrawn(Uniform({220, 100, 100}), all, Uniform({100, 100, 100}), TwoParts(), 2);
  EXPECT_EQ(at[0].miscoloured + at[1].miscoloured, 0);
  const auto above =
      CountPartsDrawn(Uniform({221, 100, 100}), all, Uniform({100, 100, 100}), TwoParts(), 2);
  EXPECT_EQ(above[0].miscoloured + above[1].miscoloured, 40 * 30);
}

TEST(PartScores, TheBlurForgivesASpeck) {
  const cv::Mat all(kSize, CV_8UC1, cv::Scalar(255));
  cv::Mat speck = Uniform({100, 100, 100});
  speck.at<cv::Vec3b>(7, 20) = {255, 255, 255};
  // σ = 2: the speck's 155 levels spread to about 155 / (2 π σ²) ≈ 6.
  const auto blurred = CountPartsDrawn(speck, all, Uniform({100, 100, 100}), TwoParts(), 2);
  EXPECT_EQ(blurred[0].miscoloured, 0);
  PartScoreOptions sharp;
  sharp.blur_sigma = 0.1;
  const auto unblurred =
      CountPartsDrawn(speck, all, Uniform({100, 100, 100}), TwoParts(), 2, sharp);
  EXPECT_EQ(unblurred[0].miscoloured, 1);
  EXPECT_EQ(unblurred[1].miscoloured, 0);
}

TEST(PartScores, BackgroundAndOtherLabelsAreLeftOutAndCountsAdd) {
  cv::Mat labels = TwoParts();
  labels(cv::Rect(0, 0, 40, 5)).setTo(0);                      // background
  labels(cv::Rect(0, 25, 40, 5)).setTo(9);                     // a label past `parts`
  cv::Mat bgra(kSize, CV_8UC4, cv::Scalar(100, 100, 100, 0));  // alpha ignored
  auto c = CountPartsDrawn(bgra, LeftCovered(), Uniform({100, 100, 100}), labels, 2);
  EXPECT_EQ(c[0].truth, 10 * 40);
  EXPECT_EQ(c[1].truth, 10 * 40);
  c[0] += c[1];
  EXPECT_EQ(c[0].truth, 800);
  EXPECT_EQ(c[0].uncovered, 200);
  EXPECT_DOUBLE_EQ(PartCounts().WrongShare(), 0.0);
}

TEST(PartScores, TheCoverAloneIsTheDrawnCountsWithoutColours) {
  const auto drawn = CountPartsDrawn(Uniform({150, 150, 150}), LeftCovered(),
                                     Uniform({100, 100, 100}), TwoParts(), 2);
  const auto cover = CountPartsCovered(LeftCovered(), TwoParts(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(cover[k].truth, drawn[k].truth);
    EXPECT_EQ(cover[k].uncovered, drawn[k].uncovered);
    EXPECT_EQ(cover[k].miscoloured, 0);
  }
}

}  // namespace
}  // namespace cmotion
