#include "cmotion/pipeline/animate.h"

#include <atomic>

#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/puppet/sequence.h"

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

TEST(Animate, AHeldPostureIsWarnedOfBeforeTheFirstFrame) {
  // Three like frames: no cycle, so frames 3-5 hold the last posture.
  const std::vector<cv::Mat> reference(3, Arch(12));
  const cv::Mat photo_mask = Arch(12);
  const cv::Mat photo(photo_mask.size(), CV_8UC3, cv::Scalar(90, 120, 150));
  AnimateOptions options;
  options.frames = 6;
  std::vector<std::string> events;
  AnimateCallbacks callbacks;
  callbacks.sink = [&](int, const cv::Mat&, const cv::Mat&) { events.push_back("frame"); };
  callbacks.before_frames = [&](const AnimateReport& early) {
    events.push_back("before");
    EXPECT_EQ(early.frames, 6);
    EXPECT_EQ(early.result.held_from, 3);
    EXPECT_EQ(early.result.frame_size, photo.size());
    ASSERT_EQ(early.WarningsBeforeFrames().size(), 1u);
    EXPECT_NE(early.WarningsBeforeFrames()[0].find("from frame 3 on the person holds"),
              std::string::npos);
  };
  const AnimateReport report =
      AnimateWithReport(photo, photo_mask, CroppedMasks(reference), {}, options, callbacks);
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[0], "before");
  EXPECT_EQ(report.frames, 6);
  for (const std::string& warning : report.Warnings()) {
    EXPECT_EQ(warning.find("holds its last posture"), std::string::npos) << "said twice";
  }
}

TEST(Animate, WhatTheBeforeFramesCallbackThrowsEndsTheRunBeforeAnyFrame) {
  const std::vector<cv::Mat> reference(3, Arch(12));
  const cv::Mat photo_mask = Arch(12);
  const cv::Mat photo(photo_mask.size(), CV_8UC3, cv::Scalar(90, 120, 150));
  int frames = 0;
  AnimateCallbacks callbacks;
  callbacks.sink = [&](int, const cv::Mat&, const cv::Mat&) { ++frames; };
  callbacks.before_frames = [](const AnimateReport&) { throw InputError("out", "too large"); };
  EXPECT_THROW(AnimateWithReport(photo, photo_mask, CroppedMasks(reference), {}, AnimateOptions{},
                                 callbacks),
               InputError);
  EXPECT_EQ(frames, 0);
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

// A solid shape whose bottom narrows: the bar of Arch() over a trapezoid
// 80 px wide at the top and `bottom` px at its foot.
cv::Mat Narrowing(int bottom) {
  cv::Mat m(170, 140, CV_8UC1, cv::Scalar(0));
  m(cv::Rect(30, 20, 80, 25)).setTo(255);
  const std::vector<cv::Point> legs = {
      {30, 45}, {110, 45}, {70 + bottom / 2, 140}, {70 - bottom / 2, 140}};
  cv::fillConvexPoly(m, legs, cv::Scalar(255));
  return m;
}

TEST(Animate, HolesTheReferenceCoversAreFilledAndNothingElseChanges) {
  // The photo stands on two legs 38 px wide with a gap of 4 between them
  // (Arch); the reference is one solid shape whose foot narrows from 80 to
  // 16 px, so the photo's legs close in over the gap. Measured: holes per
  // frame 0 0 1 1 1 left as they are, none filled (the carried reference is
  // whole there). Filling only adds coverage.
  std::vector<cv::Mat> reference;
  for (int bottom : {80, 64, 48, 32, 16}) reference.push_back(Narrowing(bottom));
  const cv::Mat photo_mask = Arch(38);
  const cv::Mat photo(photo_mask.size(), CV_8UC3, cv::Scalar(90, 120, 150));
  AnimateOptions options;
  options.background = BackgroundMode::kTransparent;
  options.carve_fill_holes = false;
  const AnimateResult left = Animate(photo, photo_mask, reference, {}, options, {});
  options.carve_fill_holes = true;
  const AnimateResult filled = Animate(photo, photo_mask, reference, {}, options, {});
  ASSERT_EQ(left.masks.size(), filled.masks.size());
  int holes_left = 0, holes_filled = 0;
  for (std::size_t t = 0; t < left.masks.size(); ++t) {
    holes_left += left.checks[t].ours.holes;
    holes_filled += filled.checks[t].ours.holes;
    EXPECT_LE(filled.checks[t].ours.holes, left.checks[t].ours.holes) << t;
    EXPECT_EQ(cv::countNonZero(left.masks[t] & ~filled.masks[t]), 0) << t;
  }
  EXPECT_GT(holes_left, 0);
  EXPECT_EQ(holes_filled, 0);
}

// A walking figure's photo driven by the adult's walk: with --travel 0 it
// walks on the spot (its centroid within a tenth of its height of where it
// starts), with 1 it travels as the reference does, scaled (measured over
// the 12 frames: 0.4 px and 52.9 px for a figure 184 px tall).
// The adult's 12-frame walk (masks) on a 480 x 300 canvas and the stocky
// figure's first frame as the photo.
struct WalkAndPhoto {
  std::vector<cv::Mat> masks;
  cv::Mat image, mask;
  WalkAndPhoto() {
    puppet::SequenceOptions ro;
    ro.frames = 12;
    ro.timing.travel = 1;
    ro.render.size = cv::Size(480, 300);
    ro.render.background = puppet::Background::kPlain;
    for (const puppet::Pose& pose : puppet::GenerateSequence(ro).poses) {
      cv::Mat m;
      puppet::RenderPose(pose, ro.render, nullptr, &m);
      masks.push_back(m);
    }
    puppet::SequenceOptions po = ro;
    po.body = puppet::BodyPreset("stocky");
    po.frames = 1;
    puppet::RenderPose(puppet::GenerateSequence(po).poses[0], po.render, &image, &mask);
    cv::cvtColor(image, image, cv::COLOR_BGRA2BGR, 3);
  }
};

TEST(Animate, TravelZeroWalksOnTheSpot) {
  const WalkAndPhoto walk;
  const std::vector<cv::Mat>& masks = walk.masks;
  const cv::Mat &image = walk.image, &mask = walk.mask;
  auto run = [&](double travel) {
    AnimateOptions options;
    options.travel = travel;
    options.background = BackgroundMode::kTransparent;
    return Animate(image, mask, masks, {}, options);
  };
  auto drift = [](const AnimateResult& r) {
    const cv::Moments a = cv::moments(r.masks.front(), true), b = cv::moments(r.masks.back(), true);
    return b.m10 / b.m00 - a.m10 / a.m00;
  };
  const double height = cv::boundingRect(mask).height;
  const AnimateResult still = run(0), moving = run(1);
  EXPECT_LT(std::abs(drift(still)), 0.1 * height) << drift(still);
  EXPECT_GT(std::abs(drift(moving)), 0.2 * height) << drift(moving);
  EXPECT_EQ(still.leaves_picture_at, -1);
  EXPECT_EQ(moving.leaves_picture_at, -1);
  // Ten times the travel takes the person out of the 480 px picture
  // (52.9 px in 12 frames at 1, from x = 106): from about frame 8 on.
  const AnimateResult far = run(10);
  EXPECT_GE(far.leaves_picture_at, 4);
  EXPECT_LE(far.leaves_picture_at, 11);
}

// The photo's outline against the reference's: the stocky figure's walk
// driven by the adult's has every part matched to reference outline of the
// length the heights give (as every case of scripts/measure-animate.sh);
// its jumping jack at full spread (frame 6 of 12: arms up, legs apart)
// does not (measured 0.315 of its outline at 556 x 818, 0.26-0.84 for the
// other motions' spread poses against the walk).
TEST(Animate, AnOutlineOfAnotherPoseIsToldFromOneThatMatches) {
  const WalkAndPhoto walk;
  AnimateOptions options;
  options.frames = 3;
  options.background = BackgroundMode::kTransparent;
  EXPECT_EQ(Animate(walk.image, walk.mask, walk.masks, {}, options).outline_mismatch, 0.0);
  puppet::SequenceOptions jo;
  jo.motion = "jumpingjack";
  jo.body = puppet::BodyPreset("stocky");
  jo.frames = 12;
  jo.render.size = cv::Size(480, 300);
  jo.render.background = puppet::Background::kPlain;
  cv::Mat image, mask;
  puppet::RenderPose(puppet::GenerateSequence(jo).poses[6], jo.render, &image, &mask);
  cv::cvtColor(image, image, cv::COLOR_BGRA2BGR, 3);
  const double spread = Animate(image, mask, walk.masks, {}, options).outline_mismatch;
  EXPECT_GT(spread, 0.1);
}

// Closed form: a ring of 40 points whose radius swells as 1 + 0.3 sin(2 pi
// t / 10) while it moves 2 px a frame to the right repeats every 10
// frames, exactly, moved 20 px; a ring that only grows never repeats.
TEST(FindCycle, FindsThePeriodAndTheDriftOfARepeatingMotion) {
  std::vector<Points2> swelling, growing;
  for (int t = 0; t < 35; ++t) {
    Points2 a(2, 40), b(2, 40);
    for (int i = 0; i < 40; ++i) {
      const double angle = 2 * M_PI * i / 40;
      const double r = 50 * (1 + 0.3 * std::sin(2 * M_PI * t / 10));
      a.col(i) << 100 + 2 * t + r * std::cos(angle), 100 + r * std::sin(angle);
      b.col(i) = (50 + 3.0 * t) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    swelling.push_back(a);
    growing.push_back(b);
  }
  const MotionCycle c = FindCycle(swelling);
  EXPECT_EQ(c.period, 10);
  EXPECT_LT(c.mismatch, 1e-9);
  EXPECT_NEAR(c.drift.x(), 20, 1e-9);
  EXPECT_NEAR(c.drift.y(), 0, 1e-9);
  EXPECT_EQ(FindCycle(growing).period, 0);
}

// A 30-frame jumping jack (the adult, 24 frames a cycle) driving a stocky
// figure for 60 frames: played round again, the frames past the
// reference's end follow the stocky figure's own jumping jack as closely
// as those before it; extended along the last step (--no-loop), they do
// not. Measured: past the end 0.95 looped, 0.58 extended, within 0.95.
TEST(Animate, ACyclicReferenceIsPlayedRoundAgainPastItsEnd) {
  puppet::SequenceOptions ro;
  ro.motion = "jumpingjack";
  ro.frames = 30;
  ro.render.background = puppet::Background::kPlain;
  const puppet::RenderedSequence ref = puppet::RenderSequence(ro, true);
  puppet::SequenceOptions to = ro;
  to.body = puppet::BodyPreset("stocky");
  to.frames = 60;
  const puppet::RenderedSequence truth = puppet::RenderSequence(to, true);
  auto past_end = [&](bool loop, AnimateResult* out) {
    AnimateOptions options;
    options.frames = 60;
    options.loop = loop;
    options.background = BackgroundMode::kTransparent;
    *out = Animate(truth.images[0], truth.masks[0], ref.masks, ref.images, options);
    double iou = 0;
    for (int t = 30; t < 60; ++t) iou += CompareMasks(out->masks[t], truth.masks[t]).iou / 30;
    return iou;
  };
  AnimateResult looped, extended;
  const double a = past_end(true, &looped), b = past_end(false, &extended);
  EXPECT_TRUE(looped.looped);
  EXPECT_EQ(looped.cycle.period, 24);
  EXPECT_FALSE(extended.looped);
  EXPECT_GT(a, 0.9) << a;
  EXPECT_GT(a, b + 0.2) << a << " against " << b;
}

// The adult performing `motion` for `frames` frames (masks and colours),
// and `body`'s first frame of it as the photo.
std::pair<puppet::RenderedSequence, puppet::RenderedSequence> ReferenceAndPhoto(
    const std::string& motion, int frames, const std::string& body) {
  puppet::SequenceOptions ro;
  ro.motion = motion;
  ro.frames = frames;
  puppet::SequenceOptions po = ro;
  po.body = puppet::BodyPreset(body);
  po.frames = 1;
  return {puppet::RenderSequence(ro, true), puppet::RenderSequence(po, true)};
}

// The frames are made several at a time: the output is the same, byte for
// byte, whatever the thread count; AnimateTo hands them over in order and
// keeps none.
TEST(Animate, TheFramesAreTheSameWhateverTheThreadCount) {
  const auto [ref, photo] = ReferenceAndPhoto("kick", 11, "child");
  AnimateOptions options;
  options.threads = 1;
  const AnimateResult one =
      Animate(photo.images[0], photo.masks[0], ref.masks, ref.images, options);
  ASSERT_EQ(one.frames.size(), 11u);
  for (int threads : {2, 3}) {
    options.threads = threads;
    std::vector<int> order;
    int same = 0;
    const AnimateResult r =
        AnimateTo(photo.images[0], photo.masks[0], ref.masks, ref.images, options,
                  [&](int t, const cv::Mat& frame, const cv::Mat& mask) {
                    order.push_back(t);
                    same += cv::norm(frame, one.frames[t], cv::NORM_INF) == 0 &&
                            cv::norm(mask, one.masks[t], cv::NORM_INF) == 0;
                  });
    EXPECT_TRUE(r.frames.empty() && r.masks.empty());
    ASSERT_EQ(order.size(), 11u);
    for (int t = 0; t < 11; ++t) EXPECT_EQ(order[t], t);
    EXPECT_EQ(same, 11) << threads << " threads";
  }
}

// The reference's colour frames read one at a time as they are needed
// (ReferenceImages) give the frames of the same frames held, each read
// once; without them the colours are not used and the frames differ.
TEST(Animate, ColourFramesReadWhenNeededGiveTheFramesOfColourFramesHeld) {
  const auto [ref, photo] = ReferenceAndPhoto("walk", 9, "stocky");
  AnimateOptions options;
  options.threads = 2;
  const AnimateResult held =
      Animate(photo.images[0], photo.masks[0], ref.masks, ref.images, options);
  std::vector<std::atomic<int>> reads(ref.images.size());
  const ReferenceImages lazy{static_cast<int>(ref.images.size()), [&](int i) {
                               ++reads[i];
                               return ref.images[i].clone();
                             }};
  int same = 0, frames = 0;
  AnimateTo(photo.images[0], photo.masks[0], CroppedMasks(ref.masks), lazy, options,
            [&](int t, const cv::Mat& frame, const cv::Mat& mask) {
              ++frames;
              same += cv::norm(frame, held.frames[t], cv::NORM_INF) == 0 &&
                      cv::norm(mask, held.masks[t], cv::NORM_INF) == 0;
            });
  EXPECT_EQ(frames, 9);
  EXPECT_EQ(same, 9);
  for (const std::atomic<int>& r : reads) EXPECT_EQ(r.load(), 1);
  const AnimateResult without = Animate(photo.images[0], photo.masks[0], ref.masks, {}, options);
  int differ = 0;
  for (int t = 1; t < 9; ++t)
    differ += cv::norm(without.frames[t], held.frames[t], cv::NORM_INF) > 0;
  EXPECT_GT(differ, 0);
}

// A photo whose mask took a piece of background beside the person (as an
// automatic cut of a real photo does): the reference's start frame leaves
// that piece out. Carved wherever the reference shows background, it is cut
// away at frame 1 (the area jumping); carried from the start, frame 1
// continues the photo.
TEST(Animate, FrameOneContinuesAPhotoTheReferenceStartLeavesPartOf) {
  WalkAndPhoto walk;
  const std::vector<cv::Mat>& masks = walk.masks;
  const cv::Mat& image = walk.image;
  cv::Mat& mask = walk.mask;
  const cv::Rect body = cv::boundingRect(mask);
  mask(cv::Rect(body.x + body.width - 4, body.y + body.height / 4, 40, body.height / 3)).setTo(255);
  auto run = [&](bool from_start) {
    AnimateOptions options;
    options.travel = 0;
    options.carve_from_start = from_start;
    options.background = BackgroundMode::kTransparent;
    const AnimateResult r = Animate(image, mask, masks, {}, options);
    return std::pair(
        cv::countNonZero(r.masks[1]) / static_cast<double>(cv::countNonZero(r.masks[0])),
        FindProblems(r.checks));
  };
  const auto [carried, carried_found] = run(true);
  const auto [cut, cut_found] = run(false);
  RecordProperty("frame_one_area",
                 std::to_string(carried) + " carried, " + std::to_string(cut) + " cut");
  EXPECT_GT(carried, 0.93);
  EXPECT_LT(cut, carried - 0.05);
  const auto area_jump_at_one = [](const std::vector<SelfCheckFinding>& found) {
    for (const SelfCheckFinding& f : found)
      if (f.frame == 1 && f.what == "area") return true;
    return false;
  };
  EXPECT_FALSE(area_jump_at_one(carried_found));
}

}  // namespace
}  // namespace cmotion
