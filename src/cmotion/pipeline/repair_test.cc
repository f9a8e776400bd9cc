#include "cmotion/pipeline/repair.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/pipeline/repair_clip.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

TEST(ParseMissing, RangesSortedAndTouchingOnesJoined) {
  const std::vector<FrameSpan> s = ParseMissing("12-15,3, 5-7,8-9", 20);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (FrameSpan{3, 3}));
  EXPECT_EQ(s[1], (FrameSpan{5, 9}));
  EXPECT_EQ(s[2], (FrameSpan{12, 15}));
  EXPECT_EQ(s[1].length(), 5);
}

TEST(ParseMissing, BadRangesAreRefusedByName) {
  for (const char* bad : {"", "5-3", "3-5,4-6", "x", "3-", "-2", "1-2,,4", "10-20", "0-19"}) {
    try {
      ParseMissing(bad, 20);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.subject(), "--missing") << bad;
    }
  }
  EXPECT_NO_THROW(ParseMissing("0-18", 20));
}

// Distance tables of clip frames whose postures are those of reference
// frames `truth_t` (a V-shaped distance around it, 0.05 per frame).
std::vector<std::vector<double>> Tables(const std::vector<double>& truth_t, int m) {
  std::vector<std::vector<double>> d;
  for (double t0 : truth_t) {
    std::vector<double> row(m);
    for (int t = 0; t < m; ++t) row[t] = 0.05 * std::abs(t - t0);
    d.push_back(row);
  }
  return d;
}

TEST(FindSpans, TwoSidedFindsTheSpanAndItsRate) {
  // Clip frames 9, 8 before a gap 10..17 and 18, 19 after it; the reference
  // plays 1.5 frames per clip frame, clip frame c at reference 20 + 1.5 (c - 9).
  auto at = [](int c) { return 20 + 1.5 * (c - 9); };
  const int m = 60;
  const std::vector<SpanChoice> spans =
      FindSpans(Tables({at(9), at(8)}, m), {9, 8}, Tables({at(18), at(19)}, m), {18, 19},
                FrameSpan{10, 17}, 0.25, 4.0);
  ASSERT_FALSE(spans.empty());
  EXPECT_EQ(spans[0].start, 20);
  EXPECT_TRUE(spans[0].end == 33 || spans[0].end == 34) << spans[0].end;  // true: 33.5
  EXPECT_NEAR(spans[0].rate, 1.5, 0.06);
  EXPECT_LT(spans[0].cost, 0.03);
  for (std::size_t k = 1; k < spans.size(); ++k) EXPECT_GE(spans[k].cost, spans[k - 1].cost);
}

TEST(FindSpans, ContextTellsTheWayDownFromTheWayUp) {
  // Two squats: the reference's depth is a triangle wave of period 40
  // frames (down over 0..20, up over 20..40, again over 40..80), and D
  // depends on the depth alone. The clip plays reference time 4 + c: the
  // gap 13..19 lies around the bottom, M_s (frame 12, t 16) going down and
  // M_e (frame 20, t 24) coming up share the depth 16. The span 24..56
  // (standing up, then down again) matches both ends as well; only the
  // context frames before the gap (going down: shallower) tell them apart.
  const int m = 81;
  auto table = [m](double depth) {
    std::vector<double> row(m);
    for (int t = 0; t < m; ++t) {
      const double d = 20 - std::abs(20 - std::fmod(t, 40.0));
      row[t] = 0.05 * std::abs(d - depth);
    }
    return row;
  };
  const std::vector<std::vector<double>> before = {table(16), table(15), table(14)};
  const std::vector<std::vector<double>> after = {table(16), table(15), table(14)};
  const std::vector<SpanChoice> with =
      FindSpans(before, {12, 11, 10}, after, {20, 21, 22}, FrameSpan{13, 19}, 0.25, 4);
  ASSERT_FALSE(with.empty());
  EXPECT_TRUE(with[0].start == 16 || with[0].start == 56) << with[0].start;
  EXPECT_EQ(with[0].end, with[0].start + 8);
  EXPECT_LT(with[0].cost, 1e-9);
  const std::vector<SpanChoice> without =
      FindSpans({before[0]}, {12}, {after[0]}, {20}, FrameSpan{13, 19}, 0.25, 4, 50);
  bool mirrored = false;
  for (const SpanChoice& s : without) mirrored = mirrored || (s.cost < 1e-9 && s.start == 24);
  EXPECT_TRUE(mirrored);
}

TEST(FindSpans, OneSidedPrefersTheContextsRate) {
  // Only frames before the gap (a gap at the clip's end): clip frame c at
  // reference 5 + 2 (c - 30); frames 30, 29, 28 before a gap 31..34.
  auto at = [](int c) { return 5 + 2.0 * (c - 30) + 10; };
  const std::vector<SpanChoice> spans = FindSpans(Tables({at(30), at(29), at(28)}, 40),
                                                  {30, 29, 28}, {}, {}, FrameSpan{31, 34}, 0.25, 4);
  ASSERT_FALSE(spans.empty());
  EXPECT_EQ(spans[0].start, 15);
  EXPECT_NEAR(spans[0].rate, 2.0, 0.15);
  // No context: the rate is 1.
  const std::vector<SpanChoice> bare =
      FindSpans(Tables({at(30)}, 40), {30}, {}, {}, FrameSpan{31, 34}, 0.25, 4);
  ASSERT_FALSE(bare.empty());
  EXPECT_DOUBLE_EQ(bare[0].rate, 1.0);
}

cv::Mat DiscLayer(cv::Point centre, int radius, cv::Scalar colour) {
  cv::Mat layer(100, 160, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::circle(layer, centre, radius, colour, cv::FILLED);
  return layer;
}

TEST(BlendAcrossGap, MovesAndFadesFromOneRenderingToTheOther) {
  // Forward: a red disc at x 40; backward: a blue one at x 120. Gap of 3:
  // weights 1/4, 1/2, 3/4 for the backward one. The disc travels 20 px a
  // frame, whole, its colour that of the rendering weighing more (no
  // cross-fade: two renderings' limbs would both show, half transparent).
  std::vector<cv::Mat> f(3, DiscLayer({40, 50}, 20, {0, 0, 240, 255}));
  std::vector<cv::Mat> b(3, DiscLayer({120, 50}, 20, {240, 0, 0, 255}));
  const std::vector<cv::Mat> out = BlendAcrossGap(f, b);
  ASSERT_EQ(out.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    cv::Mat alpha;
    cv::extractChannel(out[k], alpha, 3);
    const cv::Moments mo = cv::moments(alpha, true);
    EXPECT_NEAR(mo.m10 / mo.m00, 60 + 20 * k, 0.5) << k;
    EXPECT_NEAR(mo.m00, CV_PI * 20 * 20, 0.05 * CV_PI * 20 * 20) << k;
    const cv::Vec4b c = out[k].at<cv::Vec4b>(50, 60 + 20 * k);
    const bool forward = k + 1 < 2;  // the weight (k + 1) / 4 under 1/2
    EXPECT_EQ(c[0], forward ? 0 : 240) << k;
    EXPECT_EQ(c[2], forward ? 240 : 0) << k;
  }
  // A disc and a square of the same centre: the blend lies between them.
  std::vector<cv::Mat> f2(1, DiscLayer({80, 50}, 25, {0, 0, 200, 255}));
  cv::Mat square(100, 160, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  square(cv::Rect(60, 30, 41, 41)).setTo(cv::Scalar(200, 0, 0, 255));
  const cv::Mat mid = BlendAcrossGap(f2, {square})[0];
  cv::Mat alpha;
  cv::extractChannel(mid, alpha, 3);
  const double area = cv::countNonZero(alpha);
  EXPECT_GT(area, 41 * 41 * 0.98);
  EXPECT_LT(area, CV_PI * 25 * 25 * 1.02);
  EXPECT_EQ(alpha.at<uchar>(50, 80), 255);
  EXPECT_EQ(alpha.at<uchar>(50, 108), 0);  // outside both
}

using Rendered = puppet::RenderedSequence;

// A stocky figure's walk with frames 16..23 cut out, the adult walking at
// another speed and phase as the reference.
struct WalkGap {
  Rendered clip, ref;
  GapContext context;
  WalkGap() {
    puppet::SequenceOptions co;
    co.body = puppet::BodyPreset("stocky");
    co.frames = 40;
    clip = puppet::RenderSequence(co, true);
    puppet::SequenceOptions ro;
    ro.frames = 60;
    ro.timing.speed = 0.8;
    ro.timing.phase = 0.3;
    ro.timing.travel = 0.5;
    ro.render.size = cv::Size(720, 300);
    ro.render.background = puppet::Background::kPlain;
    ref = puppet::RenderSequence(ro, true);
    context.gap = {16, 23};
    std::vector<cv::Mat> good;
    for (int t = 0; t < 40; ++t) {
      if (t < 16 || t > 23) good.push_back(clip.images[t]);
    }
    context.background = MedianImage(good);
    for (int k = 0; k < 3; ++k) {
      context.before.push_back({15 - k, clip.images[15 - k], clip.masks[15 - k]});
      context.after.push_back({24 + k, clip.images[24 + k], clip.masks[24 + k]});
    }
  }
  double MeanIou(const GapResult& r) const {
    double sum = 0;
    for (int k = 0; k < 8; ++k) sum += CompareMasks(r.masks[k], clip.masks[16 + k]).iou;
    return sum / 8;
  }
};

TEST(RepairGap, ThePapersMethodBeatsLinearInterpolationOnAWalk) {
  const WalkGap w;
  const RepairReference reference(w.ref.masks, w.ref.images, 200);
  RepairOptions options;
  const GapResult paper = RepairGap(w.context, reference, options);
  options.method = RepairMethod::kLinear;
  const GapResult linear = RepairGap(w.context, reference, options);
  options.method = RepairMethod::kHold;
  const GapResult hold = RepairGap(w.context, reference, options);
  ASSERT_EQ(paper.method, "paper");
  ASSERT_EQ(paper.frames.size(), 8u);
  ASSERT_EQ(paper.masks.size(), 8u);
  EXPECT_EQ(paper.before, 15);
  EXPECT_EQ(paper.after, 24);
  // The span plays the reference at about its speed against the clip's
  // (0.8: 1.25 frames per clip frame).
  ASSERT_FALSE(paper.spans.empty());
  EXPECT_NEAR(paper.spans[0].rate, 1.25, 0.2);
  // Measured: paper 0.93, linear 0.78, hold 0.49 (this case).
  const double p = w.MeanIou(paper), l = w.MeanIou(linear), h = w.MeanIou(hold);
  EXPECT_GT(p, 0.88) << p;
  EXPECT_GT(p, l + 0.08) << p << " vs " << l;
  EXPECT_GT(l, h) << l << " vs " << h;
}

TEST(RepairGap, ThePapersTwoBaselinesFillTheGapAndTrailThePapersMethod) {
  const WalkGap w;
  const RepairReference reference(w.ref.masks, w.ref.images, 120);
  RepairOptions options;
  options.points = 120;
  const double paper = w.MeanIou(RepairGap(w.context, reference, options));
  for (RepairMethod m : {RepairMethod::kXu2008, RepairMethod::kDing2007}) {
    options.method = m;
    const GapResult r = RepairGap(w.context, reference, options);
    ASSERT_EQ(r.method, RepairMethodName(m));
    ASSERT_EQ(r.frames.size(), 8u);
    // M_s's template and one a gap frame, all reference frames.
    ASSERT_EQ(r.templates.size(), 9u);
    for (int t : r.templates) {
      EXPECT_GE(t, 0);
      EXPECT_LT(t, reference.frames());
    }
    // Measured on this case: paper 0.879; xu2008 0.643, ding2007 0.731 (a
    // walk's postures, but not in the order or at the pace of the gap's).
    const double iou = w.MeanIou(r);
    EXPECT_GT(iou, 0.6) << RepairMethodName(m);
    EXPECT_LT(iou, paper) << RepairMethodName(m);
  }
  // Xu's sequence never stands still: no template within two steps again.
  options.method = RepairMethod::kXu2008;
  const std::vector<int> seq = RepairGap(w.context, reference, options).templates;
  for (std::size_t k = 1; k < seq.size(); ++k) {
    EXPECT_NE(seq[k], seq[k - 1]);
    if (k >= 2) {
      EXPECT_NE(seq[k], seq[k - 2]);
    }
  }
  // One-sided: both need the two ends, and say so.
  GapContext end = w.context;
  end.after.clear();
  options.method = RepairMethod::kDing2007;
  const GapResult one = RepairGap(end, reference, options);
  EXPECT_EQ(one.method, "hold");
  EXPECT_NE(one.note.find("both sides"), std::string::npos);
}

TEST(RepairGap, TheSameWhateverTheThreadCount) {
  const WalkGap w;
  const RepairReference one(w.ref.masks, w.ref.images, 120, 1),
      two(w.ref.masks, w.ref.images, 120, 2);
  RepairOptions options;
  options.points = 120;
  options.threads = 1;
  const GapResult a = RepairGap(w.context, one, options);
  options.threads = 2;
  const GapResult b = RepairGap(w.context, two, options);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ASSERT_EQ(a.spans.size(), b.spans.size());
  for (std::size_t k = 0; k < a.spans.size(); ++k) EXPECT_EQ(a.spans[k].cost, b.spans[k].cost);
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    EXPECT_EQ(cv::norm(a.frames[k], b.frames[k], cv::NORM_INF), 0) << k;
    EXPECT_EQ(cv::norm(a.masks[k], b.masks[k], cv::NORM_INF), 0) << k;
  }
}

TEST(ParallelFor, EveryIndexOnceAndTheFirstErrorRethrown) {
  std::vector<int> hits(1000, 0);
  ParallelFor(
      1000, [&](int i) { ++hits[i]; }, 2);
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_THROW(ParallelFor(
                   100,
                   [](int i) {
                     if (i == 37) throw InputError("x", "y");
                   },
                   2),
               InputError);
  ParallelFor(0, [](int) { FAIL(); });
}

// Items 30 and 70 both fail, 30 only after a pause (so that with several
// threads 70 throws first): the error rethrown is item 30's, as a loop in
// order would give, whatever the thread count.
TEST(ParallelFor, TheLowestFailingIndexIsTheErrorRethrown) {
  for (int threads : {1, 2, 4}) {
    try {
      ParallelFor(
          100,
          [](int i) {
            if (i == 30) std::this_thread::sleep_for(std::chrono::milliseconds(30));
            if (i == 30 || i == 70) throw InputError("item " + std::to_string(i), "fails");
          },
          threads);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("item 30"), std::string::npos) << e.what();
    }
  }
}

TEST(RepairGap, AGapAtTheClipsEndIsRepairedFromOneSide) {
  WalkGap w;
  w.context.after.clear();
  const RepairReference reference(w.ref.masks, w.ref.images, 200);
  const GapResult paper = RepairGap(w.context, reference, RepairOptions{});
  EXPECT_EQ(paper.method, "paper");
  EXPECT_EQ(paper.after, -1);
  RepairOptions linear;
  linear.method = RepairMethod::kLinear;
  const GapResult held = RepairGap(w.context, reference, linear);
  EXPECT_EQ(held.method, "hold");
  EXPECT_FALSE(held.note.empty());
  // Measured: 0.68 (the travel from the frames before the gap; 0.47 with
  // the reference's own, which walks at half the clip's stride), hold 0.49.
  EXPECT_GT(w.MeanIou(paper), 0.62);
  EXPECT_GT(w.MeanIou(paper), w.MeanIou(held) + 0.1);
}

TEST(RepairGap, ASpanTooCostlyFallsBackToLinearAndSaysSo) {
  const WalkGap w;
  const RepairReference reference(w.ref.masks, w.ref.images, 200);
  RepairOptions options;
  options.max_cost = 1e-6;
  const GapResult r = RepairGap(w.context, reference, options);
  EXPECT_EQ(r.method, "linear");
  EXPECT_NE(r.note.find("costs"), std::string::npos) << r.note;
  // Past the linear mix's upper end: linear's alone, said so; inside it:
  // the synthesis mixed with linear by the cost's place in the range.
  options.max_cost = 0.6;
  options.linear_mix_from = 0;
  options.linear_mix_to = 1e-6;
  const GapResult past = RepairGap(w.context, reference, options);
  EXPECT_EQ(past.method, "linear");
  EXPECT_EQ(past.linear_mix, 1);
  options.linear_mix_to = 10;
  const GapResult mixed = RepairGap(w.context, reference, options);
  EXPECT_EQ(mixed.method, "paper");
  ASSERT_FALSE(mixed.spans.empty());
  EXPECT_NEAR(mixed.linear_mix, mixed.spans[0].cost / 10, 1e-12);
  GapContext none = w.context;
  none.before.clear();
  none.after.clear();
  EXPECT_THROW(RepairGap(none, reference, options), InputError);
}

TEST(Animate, TimesAtTheReferencesOwnFramesGiveItsOwnFrames) {
  puppet::SequenceOptions ro;
  ro.motion = "wave";
  ro.frames = 6;
  ro.render.background = puppet::Background::kPlain;
  const Rendered ref = puppet::RenderSequence(ro, true);
  puppet::SequenceOptions po;
  po.motion = "wave";
  po.body = puppet::BodyPreset("child");
  po.frames = 1;
  const Rendered photo = puppet::RenderSequence(po, true);
  AnimateOptions plain;
  const AnimateResult a = Animate(photo.images[0], photo.masks[0], ref.masks, ref.images, plain);
  AnimateOptions timed;
  timed.times = {0, 1, 2, 3, 4, 5};
  const AnimateResult b = Animate(photo.images[0], photo.masks[0], ref.masks, ref.images, timed);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t t = 0; t < a.frames.size(); ++t) {
    EXPECT_EQ(cv::norm(a.frames[t], b.frames[t], cv::NORM_INF), 0) << t;
  }
  // Half speed: frame 2 at reference time 1, the same as frame 1 above;
  // frame 1 between the reference's frames 0 and 1.
  timed.times = {0, 0.5, 1, 1.5};
  const AnimateResult half = Animate(photo.images[0], photo.masks[0], ref.masks, ref.images, timed);
  ASSERT_EQ(half.frames.size(), 4u);
  // (The root is tracked through the resampled frames, so not to the bit.)
  EXPECT_GT(CompareMasks(half.masks[2], a.masks[1]).iou, 0.98);
  const double area0 = cv::countNonZero(a.masks[0]), area1 = cv::countNonZero(a.masks[1]);
  const double mid = cv::countNonZero(half.masks[1]);
  EXPECT_NEAR(mid, 0.5 * (area0 + area1), 0.05 * area0);
}

class RepairClipTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cmotion_repair_clip_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A 40-frame stocky walk written to the clip folder with the frames of
  // `absent` left out.
  Rendered WriteWalkWithout(const std::vector<FrameSpan>& absent) {
    puppet::SequenceOptions co;
    co.body = puppet::BodyPreset("stocky");
    co.frames = 40;
    Rendered clip = puppet::RenderSequence(co, true);
    for (int t = 0; t < 40; ++t) {
      if (std::any_of(absent.begin(), absent.end(),
                      [t](const FrameSpan& s) { return t >= s.first && t <= s.last; }))
        continue;
      WritePng(dir_ / FrameName(t), clip.images[t]);
      WritePng(dir_ / MaskName(t), clip.masks[t]);
    }
    return clip;
  }
  // The same with frames 18-23 absent.
  Rendered WriteWalkWithAGap() { return WriteWalkWithout({{18, 23}}); }
  fs::path dir_;
};

TEST_F(RepairClipTest, AutoFindsAbsentAndBlackedFramesAndEveryIndexIsWritten) {
  puppet::SequenceOptions co;
  co.body = puppet::BodyPreset("child");
  co.frames = 30;
  const Rendered clip = puppet::RenderSequence(co, true);
  // Frames 10-12 absent, 20 and 21 blacked out (their masks left as well:
  // the frame's image says it is damaged).
  for (int t = 0; t < 30; ++t) {
    if (t >= 10 && t <= 12) continue;
    cv::Mat image = clip.images[t];
    if (t == 20 || t == 21) image = cv::Mat::zeros(image.size(), CV_8UC3);
    WritePng(dir_ / FrameName(t), image);
    WritePng(dir_ / MaskName(t), clip.masks[t]);
  }
  puppet::SequenceOptions ro;
  ro.frames = 40;
  ro.timing.travel = 0.5;
  ro.render.size = cv::Size(720, 300);
  ro.render.background = puppet::Background::kPlain;
  const Rendered ref = puppet::RenderSequence(ro, true);
  const RepairReference reference(ref.masks, ref.images, 120);
  ClipRepairOptions options;
  options.repair.points = 120;
  const ClipSource source(dir_);
  EXPECT_EQ(source.frames(), 30);
  std::vector<int> order;
  std::vector<bool> repaired;
  const ClipRepairReport report = RepairClip(
      source, &reference, options, [&](int i, const cv::Mat& frame, const cv::Mat& mask, bool r) {
        EXPECT_EQ(frame.type(), CV_8UC3);
        EXPECT_EQ(mask.size(), frame.size());
        order.push_back(i);
        repaired.push_back(r);
      });
  std::set<int> found;
  for (const MissingFrame& f : report.missing) {
    found.insert(f.index);
    EXPECT_EQ(f.reason, f.index <= 12 ? "absent" : "blank") << f.index;
  }
  EXPECT_EQ(found, (std::set<int>{10, 11, 12, 20, 21}));
  EXPECT_EQ(report.masks_from, "clip");
  ASSERT_EQ(report.gaps.size(), 2u);
  EXPECT_EQ(report.gaps[0].gap, (FrameSpan{10, 12}));
  EXPECT_EQ(report.gaps[1].gap, (FrameSpan{20, 21}));
  ASSERT_EQ(order.size(), 30u);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(order[i], i);
    EXPECT_EQ(repaired[i], found.count(i) == 1) << i;
  }
}

TEST_F(RepairClipTest, WithoutAReferenceThePersonsOwnMotionServes) {
  // A 40-frame walk with frames 18-23 absent: the good runs either side
  // (frames 0-17 and 24-39, each most of a 24-frame cycle) are the
  // reference candidates. Measured: IoU 0.963 over the gap; hold 0.37.
  const Rendered clip = WriteWalkWithAGap();
  ClipRepairOptions options;
  options.repair.points = 120;
  std::vector<cv::Mat> masks(40);
  const ClipRepairReport report = RepairClip(
      ClipSource(dir_), nullptr, options,
      [&](int i, const cv::Mat&, const cv::Mat& mask, bool) { masks[i] = mask.clone(); });
  ASSERT_EQ(report.gaps.size(), 1u);
  const GapResult& g = report.gaps[0];
  EXPECT_EQ(g.method, "paper");
  EXPECT_TRUE(g.reference_frames == std::make_pair(0, 17) ||
              g.reference_frames == std::make_pair(24, 39));
  double iou = 0, hold = 0;
  for (int t = 18; t <= 23; ++t) {
    iou += CompareMasks(masks[t], clip.masks[t]).iou / 6;
    hold += CompareMasks(clip.masks[17], clip.masks[t]).iou / 6;
  }
  EXPECT_GT(iou, hold + 0.2) << iou << " vs hold " << hold;
  EXPECT_GT(iou, 0.94) << iou;  // measured 0.963
}

TEST_F(RepairClipTest, AReferenceThatMatchesPoorlyGivesWayToThePersonsOwnMotion) {
  // The walk of the test above with a wave as the reference: no span of an
  // arm wave follows a stride (its best costs over own_motion_from), so the
  // person's own good frames serve instead and say so; with the fallback
  // off, the wave's span is the one used.
  const Rendered clip = WriteWalkWithAGap();
  puppet::SequenceOptions ro;
  ro.motion = "wave";
  ro.frames = 40;
  const Rendered wave = puppet::RenderSequence(ro, true);
  ClipRepairOptions options;
  options.repair.points = 120;
  const RepairReference reference(wave.masks, wave.images, options.repair.points);
  std::vector<cv::Mat> masks(40);
  auto sink = [&](int i, const cv::Mat&, const cv::Mat& mask, bool) { masks[i] = mask.clone(); };
  const ClipRepairReport own = RepairClip(ClipSource(dir_), &reference, options, sink);
  ASSERT_EQ(own.gaps.size(), 1u);
  EXPECT_EQ(own.gaps[0].method, "paper");
  EXPECT_NE(own.gaps[0].reference_frames.first, -1);
  EXPECT_NE(own.gaps[0].note.find("own frames"), std::string::npos) << own.gaps[0].note;
  double iou = 0;
  for (int t = 18; t <= 23; ++t) iou += CompareMasks(masks[t], clip.masks[t]).iou / 6;
  EXPECT_GT(iou, 0.94) << iou;  // measured 0.963

  options.repair.own_motion_from = std::numeric_limits<double>::infinity();
  const ClipRepairReport given = RepairClip(ClipSource(dir_), &reference, options, sink);
  ASSERT_EQ(given.gaps.size(), 1u);
  EXPECT_EQ(given.gaps[0].reference_frames.first, -1);
  ASSERT_FALSE(given.gaps[0].spans.empty());
  EXPECT_GT(given.gaps[0].spans[0].cost, 0.35) << "the wave matched the walk well";
}

TEST_F(RepairClipTest, ADamagedFrameKeepsItsOwnPictureAwayFromThePerson) {
  // Frame 20 of a walk is damaged: a black bar across the person, and the
  // person of frame 0 spliced in where they stood then, while the frame's
  // light is 30 levels brighter than the clip's. Something else stands in
  // frames 15-25 (a red square in a corner: not in the clip's median, but
  // in the frames beside the gap). Repaired, the person is synthesized, the
  // spliced copy is gone, and the rest of the frame is the frame's own;
  // with keep_damaged_background off, the clip's median replaces it all.
  puppet::SequenceOptions co;
  co.body = puppet::BodyPreset("stocky");
  co.frames = 40;
  const Rendered clip = puppet::RenderSequence(co, true);
  const cv::Rect square(4, 4, 24, 24);
  cv::Mat truth;
  cv::add(clip.images[20], cv::Scalar::all(30), truth);
  cv::rectangle(truth, square, cv::Scalar(0, 0, 255), cv::FILLED);
  cv::Mat damaged = truth.clone();
  const cv::Rect person = cv::boundingRect(clip.masks[20]);
  cv::rectangle(
      damaged,
      cv::Rect(person.x - 5, person.y + person.height / 4, person.width + 10, person.height / 3),
      cv::Scalar::all(0), cv::FILLED);
  clip.images[0].copyTo(damaged, clip.masks[0]);
  ASSERT_EQ(cv::countNonZero(clip.masks[0] & clip.masks[20]), 0) << "the copy overlaps";
  for (int t = 0; t < 40; ++t) {
    cv::Mat frame = t == 20 ? damaged : clip.images[t].clone();
    if (t >= 15 && t <= 25 && t != 20)
      cv::rectangle(frame, square, cv::Scalar(0, 0, 255), cv::FILLED);
    WritePng(dir_ / FrameName(t), frame);
    if (t != 20) WritePng(dir_ / MaskName(t), clip.masks[t]);
  }
  cv::Mat away;  // farther than 15 pixels from the person
  cv::dilate(clip.masks[20], away, cv::getStructuringElement(cv::MORPH_ELLIPSE, {31, 31}));
  away = away == 0;
  ClipRepairOptions options;
  options.missing = "20";
  options.repair.points = 120;
  for (const bool keep : {true, false}) {
    options.keep_damaged_background = keep;
    cv::Mat frame, mask;
    RepairClip(ClipSource(dir_), nullptr, options,
               [&](int i, const cv::Mat& f, const cv::Mat& m, bool repaired) {
                 if (i != 20) return;
                 EXPECT_TRUE(repaired);
                 frame = f.clone();
                 mask = m.clone();
               });
    ASSERT_FALSE(frame.empty());
    cv::Mat diff;
    cv::absdiff(frame, truth, diff);
    const double away_error = cv::mean(diff, away)[0];
    EXPECT_GT(CompareMasks(mask, clip.masks[20]).iou, 0.95) << keep;  // measured 0.973
    cv::Mat copy_diff;
    cv::absdiff(frame, truth, copy_diff);
    const double copy_error = cv::mean(copy_diff, clip.masks[0])[0];
    if (keep) {
      EXPECT_LT(away_error, 1.0);  // measured 0.003
      EXPECT_LT(copy_error, 4.0) << "the spliced copy of the person shows";
      EXPECT_EQ(frame.at<cv::Vec3b>(10, 10), cv::Vec3b(0, 0, 255));
      // Where the bar lay outside the repaired person, the median shows.
      cv::Mat black;
      cv::inRange(frame, cv::Scalar::all(0), cv::Scalar::all(0), black);
      EXPECT_EQ(cv::countNonZero(black), 0) << "the black bar shows";
    } else {
      EXPECT_GT(away_error, 20.0);
    }
  }
}

TEST_F(RepairClipTest, TheSameWhateverTheThreadCountAndTheReadingAhead) {
  // Three gaps: on two threads they are repaired side by side, each on one
  // thread, and the clip is read a few frames ahead; on one, in turn.
  WriteWalkWithout({{6, 9}, {18, 21}});
  puppet::SequenceOptions ro;
  ro.frames = 30;
  const Rendered ref = puppet::RenderSequence(ro, true);
  ClipRepairOptions options;
  options.missing = "6-9,18-21,30-32";  // 30-32 present: damaged
  options.repair.points = 120;
  const RepairReference reference(ref.masks, ref.images, options.repair.points);
  std::vector<std::vector<cv::Mat>> runs;
  for (const int threads : {1, 2}) {
    options.repair.threads = threads;
    std::vector<cv::Mat> out;
    RepairClip(ClipSource(dir_, threads > 1), &reference, options,
               [&](int, const cv::Mat& frame, const cv::Mat& mask, bool) {
                 out.push_back(frame.clone());
                 out.push_back(mask.clone());
               });
    runs.push_back(std::move(out));
  }
  ASSERT_EQ(runs[0].size(), 80u);
  ASSERT_EQ(runs[1].size(), runs[0].size());
  for (std::size_t k = 0; k < runs[0].size(); ++k) {
    EXPECT_EQ(cv::norm(runs[0][k], runs[1][k], cv::NORM_INF), 0) << "frame " << k / 2;
  }
}

TEST_F(RepairClipTest, AFrameThatCannotBeReadIsNamedWhenReadAhead) {
  const Rendered clip = WriteWalkWithAGap();
  std::ofstream(dir_ / FrameName(30)) << "not a png";
  ClipRepairOptions options;
  options.missing = "18-23";
  options.repair.points = 120;
  try {
    RepairClip(ClipSource(dir_, true), nullptr, options,
               [](int, const cv::Mat&, const cv::Mat&, bool) {});
    ADD_FAILURE() << "a broken frame was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(FrameName(30)), std::string::npos) << e.what();
  }
}

TEST_F(RepairClipTest, ThePersonNamedAmongSeveralIsTheOneRepaired) {
  // Two people walk the same way, a larger one ahead; frames 18-23 are
  // absent and there are no masks. Each frame's largest foreground region
  // is the one ahead, so by default the gap is filled with them; named by
  // a point on them in frame 17 (--person), the one behind is tracked and
  // repaired. Measured: by default the gap's masks match the one ahead
  // (IoU 0.938) and not the one named (0); named, 0.962.
  puppet::SequenceOptions ao, bo;
  ao.body = puppet::BodyPreset("stocky");
  ao.frames = bo.frames = 40;
  ao.render.size = bo.render.size = cv::Size(720, 300);
  ao.start_x = 70;
  bo.start_x = 330;
  bo.adult_stature_px = 240;
  const Rendered a = puppet::RenderSequence(ao, true), b = puppet::RenderSequence(bo, true);
  for (int t = 0; t < 40; ++t) {
    cv::Mat near_b;
    cv::dilate(b.masks[t], near_b, cv::getStructuringElement(cv::MORPH_RECT, {21, 21}));
    ASSERT_EQ(cv::countNonZero(a.masks[t] & near_b), 0) << "the two touch in frame " << t;
    ASSERT_GT(cv::countNonZero(b.masks[t]), 1.2 * cv::countNonZero(a.masks[t])) << t;
    if (t >= 18 && t <= 23) continue;
    cv::Mat frame = a.images[t].clone();
    b.images[t].copyTo(frame, b.masks[t]);
    WritePng(dir_ / FrameName(t), frame);
  }
  ClipRepairOptions options;
  options.missing = "18-23";
  options.repair.points = 120;
  auto gap_iou = [&](const cv::Mat* masks, const Rendered& truth) {
    double iou = 0;
    for (int t = 18; t <= 23; ++t) iou += CompareMasks(masks[t], truth.masks[t]).iou / 6;
    return iou;
  };
  std::vector<cv::Mat> masks(40);
  auto sink = [&](int i, const cv::Mat&, const cv::Mat& mask, bool) { masks[i] = mask.clone(); };
  const ClipRepairReport largest = RepairClip(ClipSource(dir_), nullptr, options, sink);
  EXPECT_EQ(largest.masks_from, "extracted");
  EXPECT_EQ(largest.person_track, -1);
  EXPECT_EQ(largest.several_people_at, (std::vector<int>{17, 24})) << "no warning";
  EXPECT_GT(gap_iou(masks.data(), b), 0.8);
  EXPECT_LT(gap_iou(masks.data(), a), 0.05);

  std::vector<cv::Point> on_a;
  cv::findNonZero(a.masks[17], on_a);
  options.person_seed = on_a[on_a.size() / 2];
  const ClipRepairReport named = RepairClip(ClipSource(dir_), nullptr, options, sink);
  EXPECT_EQ(named.masks_from, "tracked");
  EXPECT_TRUE(named.several_people_at.empty());
  EXPECT_GE(named.person_track, 0);
  EXPECT_EQ(named.people, 2);
  EXPECT_EQ(named.person_first, 0);
  EXPECT_EQ(named.person_last, 39) << "the gap was not bridged";
  EXPECT_NE(named.person_why.find("in frame 17"), std::string::npos) << named.person_why;
  const double iou = gap_iou(masks.data(), a);
  EXPECT_GT(iou, 0.85) << iou;  // measured 0.962
  // The good frames carry the track's masks: the person behind alone.
  EXPECT_GT(CompareMasks(masks[30], a.masks[30]).iou, 0.9);

  // By its id, the same track; a point on nobody is refused by name.
  options.person_seed = {-1, -1};
  options.person_id = named.person_track;
  EXPECT_EQ(RepairClip(ClipSource(dir_), nullptr, options, sink).person_track, named.person_track);
  options.person_id = -1;
  options.person_seed = {5, 5};
  try {
    RepairClip(ClipSource(dir_), nullptr, options, sink);
    ADD_FAILURE() << "a point on nobody was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.subject(), "--person");
  }
}

}  // namespace
}  // namespace cmotion
