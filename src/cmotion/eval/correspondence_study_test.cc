#include "cmotion/eval/correspondence_study.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cmotion/puppet/body.h"
#include "cmotion/puppet/motion.h"

namespace cmotion {
namespace {

TEST(CorrespondenceStudy, RowsPerMotionAndBodyPoolToTheTotals) {
  // One start frame per body: a row per motion, body and kind (no
  // cross-body row for the reference body), and each kind's total over
  // every row equals its totals per motion and per body, pooled again by
  // scored points.
  CorrespondenceStudyOptions o;
  o.start_frames = {3};
  const std::vector<CorrespondenceStudyRow> rows = RunCorrespondenceStudy(o);
  const auto& motions = puppet::MotionNames();
  const auto& bodies = puppet::BodyPresetNames();
  EXPECT_EQ(rows.size(), motions.size() * (3 * bodies.size() - 1));
  std::set<std::string> seen;
  for (const CorrespondenceStudyRow& r : rows) {
    EXPECT_TRUE(seen.insert(r.motion + "/" + r.body + "/" + PairKindName(r.kind)).second);
    EXPECT_FALSE(r.kind == PairKind::kCrossBody && r.body == o.reference_body);
    EXPECT_EQ(r.accuracy.pairs, 1);
    EXPECT_GT(r.accuracy.points, 0);
  }
  for (PairKind kind : {PairKind::kConsecutive, PairKind::kFiveApart, PairKind::kCrossBody}) {
    const StageAccuracy all = TotalForKind(rows, kind);
    for (const auto* groups : {&motions, &bodies}) {
      double final = 0;
      int points = 0, pairs = 0;
      for (const std::string& g : *groups) {
        const StageAccuracy a =
            groups == &motions ? TotalForKind(rows, kind, g) : TotalForKind(rows, kind, "", g);
        final += a.final * a.points;
        points += a.points;
        pairs += a.pairs;
      }
      EXPECT_EQ(points, all.points);
      EXPECT_EQ(pairs, all.pairs);
      EXPECT_NEAR(final / points, all.final, 1e-12);
    }
    EXPECT_GT(all.final, all.assignment) << PairKindName(kind);
  }
}

}  // namespace
}  // namespace cmotion
