#include "cmotion/puppet/puppet.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion::puppet {
namespace {

using Vec2 = Eigen::Vector2d;

SequenceOptions Options(const std::string& motion, const std::string& body, int frames) {
  SequenceOptions o;
  o.motion = motion;
  o.body = BodyPreset(body);
  o.frames = frames;
  return o;
}

TEST(Body, PresetsAreConsistentAndDistinct) {
  for (const std::string& name : BodyPresetNames()) {
    const Body b = BodyPreset(name);
    EXPECT_NO_THROW(b.Check()) << name;
    EXPECT_NEAR(b.VerticalSum(), 1.0, 1e-9) << name;
  }
  EXPECT_LT(BodyPreset("child").stature, BodyPreset("adult").stature);
  EXPECT_GT(BodyPreset("stocky").chest_radius, BodyPreset("tall-slim").chest_radius * 1.5);
  EXPECT_THROW(BodyPreset("giant"), InputError);
  EXPECT_THROW(MotionByName("moonwalk"), InputError);
}

// Every motion with every body renders a single figure of the expected
// height, standing on the ground line, inside the canvas.
TEST(Puppet, EveryMotionAndBodyRenders) {
  for (const std::string& motion : MotionNames()) {
    for (const std::string& body : BodyPresetNames()) {
      SequenceOptions o = Options(motion, body, 12);
      o.timing.travel = 0.5;
      const Sequence seq = GenerateSequence(o);
      ASSERT_EQ(seq.poses.size(), 12u);
      const double S = o.StaturePx(o.body);
      for (int t = 0; t < 12; t += 3) {
        cv::Mat image, mask;
        RenderPose(seq.poses[t], o.render, &image, &mask);
        const cv::Rect box = cv::boundingRect(mask);
        EXPECT_GT(cv::countNonZero(mask), 0.02 * S * S) << motion << " " << body << " " << t;
        EXPECT_LE(box.height, 1.25 * S) << motion << " " << body;
        EXPECT_GT(box.height, 0.3 * S) << motion << " " << body;
        EXPECT_GT(box.x, 0) << motion << " " << body << " " << t;
        EXPECT_LT(box.x + box.width, o.render.size.width) << motion << " " << body << " " << t;
        EXPECT_EQ(image.type(), CV_8UC3);
      }
      // Soles on the ground, except where the motion lifts the body.
      const double lift = MotionLift(seq.motion, o.timing.PhaseAt(0)) * S;
      EXPECT_NEAR(seq.poses[0].LowestY() + lift, 0.95 * o.render.size.height, 1e-6);
    }
  }
}

TEST(Puppet, StandingAdultIsItsStatureTall) {
  const Body b = BodyPreset("adult");
  const Pose pose = BuildPose(b, View::kFront, JointAngles{}, Vec2(180, 200), 200);
  // Head top minus sole: head top is the head capsule's far cap.
  const Capsule& head = pose.parts[static_cast<int>(Part::kHead)];
  const double top = std::min(head.a.y() - head.ra, head.b.y() - head.rb);
  EXPECT_NEAR(pose.LowestY() - top, 200.0, 200 * 0.02);
}

TEST(Puppet, RenderingIsDeterministic) {
  const SequenceOptions o = Options("run", "stocky", 5);
  const Sequence a = GenerateSequence(o), b = GenerateSequence(o);
  cv::Mat ia, ma, ib, mb;
  RenderPose(a.poses[4], o.render, &ia, &ma);
  RenderPose(b.poses[4], o.render, &ib, &mb);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(ma, mb, cv::NORM_INF), 0);
}

// The part labels are the mask's pixels, each the front-most part there
// (PartAt), and the groups follow the parts.
TEST(Puppet, PartLabelsAreTheFrontMostPartOnTheMask) {
  const SequenceOptions o = Options("walk", "adult", 6);
  const Sequence seq = GenerateSequence(o);
  cv::Mat image, mask, parts;
  RenderPose(seq.poses[5], o.render, &image, &mask, &parts);
  ASSERT_EQ(parts.type(), CV_8UC1);
  int seen[kPartCount] = {};
  for (int y = 0; y < parts.rows; ++y) {
    for (int x = 0; x < parts.cols; ++x) {
      const int label = parts.at<uchar>(y, x);
      ASSERT_EQ(label > 0, mask.at<uchar>(y, x) == 255) << x << "," << y;
      ASSERT_EQ(label - 1, seq.poses[5].PartAt(Vec2(x + 0.5, y + 0.5))) << x << "," << y;
      if (label > 0) ++seen[label - 1];
    }
  }
  EXPECT_GT(seen[static_cast<int>(Part::kHead)], 100);
  EXPECT_GT(seen[static_cast<int>(Part::kFoot0)] + seen[static_cast<int>(Part::kFoot1)], 20);
  const cv::Mat groups = PartGroupLabels(parts);
  for (int y = 0; y < parts.rows; ++y) {
    for (int x = 0; x < parts.cols; ++x) {
      const int label = parts.at<uchar>(y, x);
      const int expected = label == 0 ? 0 : 1 + static_cast<int>(GroupOfPart(label - 1));
      ASSERT_EQ(groups.at<uchar>(y, x), expected);
    }
  }
  EXPECT_EQ(GroupOfPart(static_cast<int>(Part::kHand1)), PartGroup::kArms);
  EXPECT_EQ(GroupOfPart(static_cast<int>(Part::kFoot0)), PartGroup::kLegs);
  EXPECT_EQ(GroupOfPart(static_cast<int>(Part::kNeck)), PartGroup::kBody);
  EXPECT_STREQ(PartGroupName(static_cast<int>(PartGroup::kArms)), "arms");
}

// MaterialInside and PointOf are inverse: a pixel's material maps back to it.
TEST(Puppet, MaterialRoundTripsInsideTheFigure) {
  const Sequence seq = GenerateSequence(Options("jumpingjack", "child", 10));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0, 360), uy(0, 300);
  int inside = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    const auto m = seq.poses[6].MaterialInside(p);
    if (!m) continue;
    ++inside;
    EXPECT_LT((seq.poses[6].PointOf(*m) - p).norm(), 1e-9);
    EXPECT_LE(std::hypot(m->e_along, m->e_perp), 1.0 + 1e-9);
  }
  EXPECT_GT(inside, 50);
}

// A boundary material lies on its part's surface in every pose, and a point
// of the silhouette outline maps to the outline of the same pose.
TEST(Puppet, BoundaryMaterialLiesOnTheSurface) {
  const Sequence seq = GenerateSequence(Options("walk", "adult", 8));
  const Pose& pose = seq.poses[3];
  const Vec2 p = pose.parts[static_cast<int>(Part::kHead)].a + Vec2(0, -60);  // above head
  const Material m = pose.MaterialOnBoundary(p);
  EXPECT_EQ(m.part, static_cast<int>(Part::kHead));
  for (const Pose& other : seq.poses) {
    EXPECT_NEAR(other.parts[m.part].Distance(other.PointOf(m)), 0.0, 1e-9);
  }
}

// The truth for animate: body B moves by A's root motion times the stature
// ratio, starting from its own grounded start.
TEST(Puppet, RootFromScalesTheDonorsRootMotion) {
  SequenceOptions a = Options("walk", "adult", 20);
  SequenceOptions b = Options("walk", "child", 20);
  b.root_from = BodyPreset("adult");
  SequenceOptions b_own = Options("walk", "child", 20);
  const Sequence sa = GenerateSequence(a), sb = GenerateSequence(b), sown = GenerateSequence(b_own);
  const double ratio = BodyPreset("child").stature / BodyPreset("adult").stature;
  EXPECT_LT((sb.poses[0].root - sown.poses[0].root).norm(), 1e-9);
  for (int t = 0; t < 20; ++t) {
    const Vec2 expected = sb.poses[0].root + ratio * (sa.poses[t].root - sa.poses[0].root);
    EXPECT_LT((sb.poses[t].root - expected).norm(), 1e-9) << t;
  }
  EXPECT_GT(sa.poses[19].root.x() - sa.poses[0].root.x(), 50);  // the walk travels
}

TEST(Puppet, MetaValidatesAndCorruptionIsCaught) {
  const SequenceOptions o = Options("kick", "long-legged", 6);
  const Sequence seq = GenerateSequence(o);
  nlohmann::json meta = SequenceMeta(seq, o);
  EXPECT_NO_THROW(ValidateSequenceMeta(meta, "meta.json"));
  EXPECT_EQ(meta["frames"].size(), 6u);
  nlohmann::json broken = meta;
  broken["frames"][2]["joints"].erase("knee_1");
  EXPECT_THROW(ValidateSequenceMeta(broken, "meta.json"), InputError);
  broken = meta;
  broken["body"]["torso"] = "long";
  EXPECT_THROW(ValidateSequenceMeta(broken, "meta.json"), InputError);
  broken = meta;
  broken.erase("frames");
  EXPECT_THROW(ValidateSequenceMeta(broken, "meta.json"), InputError);
}

}  // namespace
}  // namespace cmotion::puppet
