#include "cmotion/pipeline/animate/report.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace cmotion {
namespace {

AnimateReport SomeReport() {
  AnimateReport report;
  report.image = "photo.png";
  report.reference = "ref/";
  report.reference_frames = 12;
  report.frames = 20;
  report.result.start = 2;
  report.result.checks.resize(20);
  return report;
}

TEST(AnimateReport, ToJsonHoldsTheInputsOptionsAndFindings) {
  AnimateReport report = SomeReport();
  report.options.background = BackgroundMode::kColour;
  report.options.colour = cv::Scalar(0x33, 0x22, 0x11);
  report.options.canvas_fit = true;
  report.result.canvas_offset = {7, 3};
  const nlohmann::json run = nlohmann::json::parse(report.ToJson());
  EXPECT_EQ(run["command"], "animate");
  EXPECT_EQ(run["image"], "photo.png");
  EXPECT_EQ(run["frames"], 20);
  EXPECT_EQ(run["parameters"]["background"], "#112233");
  EXPECT_EQ(run["parameters"]["start"], 2);
  EXPECT_EQ(run["canvas"]["mode"], "fit");
  EXPECT_EQ(run["canvas"]["offset"], nlohmann::json({7, 3}));
  EXPECT_EQ(run["self_check"]["frames"].size(), 20u);
  EXPECT_FALSE(run.contains("cycle"));
  EXPECT_FALSE(run.contains("pose_match"));
}

TEST(AnimateReport, WarnsOfAPoseFarFromTheReferenceAndOfAHeldPosture) {
  AnimateReport report = SomeReport();
  EXPECT_TRUE(report.Warnings().empty());
  report.result.start_distances = {0.9, 0.7, 0.8};
  report.result.nearest_frame = 1;
  report.result.held_from = 10;
  EXPECT_TRUE(report.PoseFar());
  EXPECT_FALSE(report.BetterStart());
  const std::vector<std::string> warnings = report.Warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("far from every reference frame"), std::string::npos);
  // The held posture is known before the frames, and said then alone.
  const std::vector<std::string> before = report.WarningsBeforeFrames();
  ASSERT_EQ(before.size(), 1u);
  EXPECT_NE(before[0].find("from frame 10 on the person holds"), std::string::npos);
  const nlohmann::json run = nlohmann::json::parse(report.ToJson());
  EXPECT_EQ(run["pose_match"]["far"], true);
  EXPECT_EQ(run["cycle"]["held_from"], 10);
}

TEST(AnimateReport, ABetterStartIsSaidWhenThePoseIsNearAnother) {
  AnimateReport report = SomeReport();
  report.result.start_distances = {0.2, 0.4, 0.45};
  report.result.nearest_frame = 0;
  EXPECT_FALSE(report.PoseFar());
  EXPECT_TRUE(report.BetterStart());
  ASSERT_EQ(report.Warnings().size(), 1u);
  EXPECT_NE(report.Warnings()[0].find("--start auto starts there"), std::string::npos);
}

}  // namespace
}  // namespace cmotion
