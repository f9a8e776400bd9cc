#include "cmotion/pipeline/repair/report.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace cmotion {
namespace {

TEST(RepairReport, ToJsonHoldsTheGapsTheMissingFramesAndTheParameters) {
  RepairReport report;
  report.video = "clip";
  report.reference = "ref";
  report.reference_source = R"({"from":"masks","frames":60})";
  report.repair.method = RepairMethod::kXu2008;
  report.repair.context = 3;
  report.frames = 30;
  report.missing = {{10, "absent"}, {11, "blank"}};
  GapResult g;
  g.gap = {10, 11};
  g.before = 9;
  g.after = 12;
  g.method = "linear";
  g.spans = {{4, 8, 1.5, 0.25}};
  g.reference_frames = {0, 8};
  report.gaps.push_back(g);
  report.seconds = 2.5;
  const nlohmann::json j = report.ToJson();
  EXPECT_EQ(j["command"], "repair");
  EXPECT_EQ(j["video"], "clip");
  EXPECT_EQ(j["reference"], "ref");
  EXPECT_EQ(j["reference_source"]["frames"], 60);
  EXPECT_EQ(j["method"], "xu2008");
  EXPECT_EQ(j["parameters"]["context"], 3);
  EXPECT_EQ(j["frames"], 30);
  ASSERT_EQ(j["missing"].size(), 2u);
  EXPECT_EQ(j["missing"][1]["reason"], "blank");
  ASSERT_EQ(j["gaps"].size(), 1u);
  EXPECT_EQ(j["gaps"][0]["first"], 10);
  EXPECT_EQ(j["gaps"][0]["after"], 12);
  EXPECT_EQ(j["gaps"][0]["spans"][0]["rate"], 1.5);
  EXPECT_EQ(j["gaps"][0]["reference_frames"][1], 8);
  EXPECT_TRUE(j["person"].is_null()) << "no person tracked";
  EXPECT_EQ(j["seconds"]["total"], 2.5);
}

TEST(RepairReport, ATrackedPersonAndNoReferenceFramesAreWritten) {
  RepairReport report;
  report.person_track = 2;
  report.person_first = 5;
  report.person_last = 40;
  report.people = 3;
  GapResult g;
  report.gaps.push_back(g);
  const nlohmann::json j = report.ToJson();
  EXPECT_EQ(j["person"]["track"], 2);
  EXPECT_EQ(j["person"]["frames"][1], 40);
  EXPECT_EQ(j["reference_source"]["from"], "self");
  EXPECT_TRUE(j["gaps"][0]["reference_frames"].is_null());
}

}  // namespace
}  // namespace cmotion
