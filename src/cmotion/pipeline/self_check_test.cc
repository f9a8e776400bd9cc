#include "cmotion/pipeline/self_check.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace cmotion {
namespace {

cv::Mat Blank() { return cv::Mat::zeros(120, 100, CV_8UC1); }

TEST(SelfCheck, CountsPiecesHolesAndTheFeetOfDrawnShapes) {
  cv::Mat ring = Blank();
  cv::circle(ring, {50, 50}, 30, cv::Scalar(255), -1);
  cv::circle(ring, {50, 50}, 12, cv::Scalar(0), -1);
  cv::circle(ring, {50, 25}, 1, cv::Scalar(0), -1);  // a speck: no hole
  const SilhouetteFigures r = MeasureSilhouette(ring);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.holes, 1);
  EXPECT_EQ(r.top, 20);
  EXPECT_EQ(r.bottom, 80);
  EXPECT_FALSE(r.at_border);

  cv::Mat two = Blank();
  cv::rectangle(two, cv::Rect(0, 10, 30, 100), cv::Scalar(255), -1);
  cv::rectangle(two, cv::Rect(60, 10, 30, 100), cv::Scalar(255), -1);
  // A notch open to the outside is no hole.
  cv::rectangle(two, cv::Rect(70, 100, 5, 10), cv::Scalar(0), -1);
  const SilhouetteFigures t = MeasureSilhouette(two);
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.holes, 0);
  EXPECT_TRUE(t.at_border);
  EXPECT_EQ(MeasureSilhouette(Blank()).area, 0);
}

FrameCheck Step(int ours_area, int ref_area, int ours_bottom, int ref_bottom) {
  FrameCheck c;
  c.ours.area = ours_area;
  c.reference.area = ref_area;
  c.ours.components = c.reference.components = 1;
  c.ours.top = 0;
  c.ours.bottom = ours_bottom;
  c.reference.top = 0;
  c.reference.bottom = ref_bottom;
  return c;
}

TEST(SelfCheck, FlagsOnlyWhatTheReferenceDoesNotDo) {
  std::vector<FrameCheck> frames = {Step(1000, 500, 99, 49), Step(1050, 520, 99, 49),
                                    // Both shrink by a third: a squat.
                                    Step(700, 350, 99, 49),
                                    // Ours alone jumps back.
                                    Step(1000, 360, 99, 49),
                                    // Ours rises off the ground, the reference's stays.
                                    Step(1000, 360, 90, 49),
                                    // Both rise: a jump.
                                    Step(1000, 360, 80, 40)};
  frames[5].ours.holes = 1;
  frames[5].reference.holes = 1;
  frames[2].ours.holes = 1;
  const std::vector<SelfCheckFinding> found = FindProblems(frames);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].frame, 2);
  EXPECT_EQ(found[0].what, "holes");
  EXPECT_EQ(found[1].frame, 3);
  EXPECT_EQ(found[1].what, "area");
  EXPECT_NEAR(found[1].ours, 300.0 / 700.0, 1e-9);
  EXPECT_EQ(found[2].frame, 4);
  EXPECT_EQ(found[2].what, "ground");
  EXPECT_EQ(SummarizeProblems(found, 6),
            "3 of 6 frames flagged (area jumps at 3; feet off the ground at 4; holes at 2)");
}

}  // namespace
}  // namespace cmotion
