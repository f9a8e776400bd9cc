#include "cmotion/match/correspondence.h"

#include <algorithm>
#include <numbers>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/eval/correspondence_truth.h"
#include "cmotion/eval/noise.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

// Brute force of eq. 3 on a cycle: the largest subset whose matches are in
// cyclic order (at most one descent going once around, wrap included).
int BruteForceCyclicOrder(const std::vector<int>& match) {
  const int n = static_cast<int>(match.size());
  int best = 0;
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> v;
    for (int i = 0; i < n; ++i) {
      if (mask & (1 << i)) v.push_back(match[i]);
    }
    int descents = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v.size() > 1 && v[(k + 1) % v.size()] <= v[k]) ++descents;
    }
    if (v.size() == 1 || descents <= 1) best = std::max(best, static_cast<int>(v.size()));
  }
  return best;
}

// Frames t and t + gap of the adult figure performing each of `motions` (a
// sequence of `frames`, travel halved): both frames' images, their contours
// described without colours, and the true correspondence.
struct FigurePair {
  cv::Mat image_a, image_b;
  DescribedContour a, b;  // without colours
  CorrespondenceTruth truth;
};
std::vector<FigurePair> FigurePairs(const std::vector<const char*>& motions,
                                    const std::vector<int>& starts, int gap, int frames) {
  std::vector<FigurePair> pairs;
  for (const char* motion : motions) {
    puppet::SequenceOptions o;
    o.motion = motion;
    o.frames = frames;
    o.timing.travel = 0.5;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    for (int t : starts) {
      FigurePair p;
      cv::Mat ma, mb;
      puppet::RenderPose(seq.poses[t], o.render, &p.image_a, &ma);
      puppet::RenderPose(seq.poses[t + gap], o.render, &p.image_b, &mb);
      p.a = Describe(ExtractContour(ma));
      p.b = Describe(ExtractContour(mb));
      p.truth = TrueCorrespondence(seq.poses[t], p.a.points, seq.poses[t + gap], p.b.points);
      pairs.push_back(std::move(p));
    }
  }
  return pairs;
}

TEST(CyclicOrder, MatchesBruteForce) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 8;
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    const std::vector<bool> member = LongestCyclicOrderedSubset(perm, n);
    const int size = static_cast<int>(std::count(member.begin(), member.end(), true));
    EXPECT_EQ(size, BruteForceCyclicOrder(perm)) << "trial " << trial;
    // The members themselves are in cyclic order.
    std::vector<int> v;
    for (int i = 0; i < n; ++i) {
      if (member[i]) v.push_back(perm[i]);
    }
    int descents = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v.size() > 1 && v[(k + 1) % v.size()] <= v[k]) ++descents;
    }
    EXPECT_LE(descents, 1);
  }
}

TEST(CyclicOrder, RotationIsFullyOrderedAndASwapIsFound) {
  const int n = 50;
  std::vector<int> match(n);
  for (int i = 0; i < n; ++i) match[i] = (i + 13) % n;
  auto member = LongestCyclicOrderedSubset(match, n);
  EXPECT_EQ(std::count(member.begin(), member.end(), true), n);
  std::swap(match[20], match[30]);
  member = LongestCyclicOrderedSubset(match, n);
  EXPECT_EQ(std::count(member.begin(), member.end(), true), n - 2);
}

// Every start tried with an O(n²) longest increasing subsequence: the
// reference for the pruned search (which tries every 4th start first) on
// contour-sized problems, mostly ordered with local and long-range errors.
int AllStartsCyclicOrder(const std::vector<int>& match, int target) {
  const int n = static_cast<int>(match.size());
  int best = 0;
  for (int q = 0; q < n; ++q) {
    std::vector<int> v(n), len(n, 0);
    for (int k = 0; k < n; ++k) v[k] = ((match[(q + k) % n] - match[q]) % target + target) % target;
    for (int k = 0; k < n; ++k) {
      len[k] = 1;
      for (int p = 0; p < k; ++p) {
        if (v[p] < v[k]) len[k] = std::max(len[k], len[p] + 1);
      }
      best = std::max(best, len[k]);
    }
  }
  return best;
}

TEST(CyclicOrder, PrunedStartsAreExactOnContourSizedProblems) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 60 + trial % 3 * 40;
    std::vector<int> match(n);
    const int shift = static_cast<int>(rng() % n);
    for (int i = 0; i < n; ++i) match[i] = (i + shift) % n;
    // Up to half the points thrown anywhere: the pruning must fall back.
    const int errors = static_cast<int>(rng() % (n / 2));
    for (int e = 0; e < errors; ++e) match[rng() % n] = static_cast<int>(rng() % n);
    const std::vector<bool> member = LongestCyclicOrderedSubset(match, n);
    EXPECT_EQ(static_cast<int>(std::count(member.begin(), member.end(), true)),
              AllStartsCyclicOrder(match, n))
        << "trial " << trial << ", " << errors << " errors";
  }
}

// The same contour with its start moved: every final match is exact.
TEST(Correspondence, RecoversACyclicShift) {
  puppet::SequenceOptions o;
  o.motion = "wave";
  o.frames = 4;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  cv::Mat mask;
  puppet::RenderPose(seq.poses[2], o.render, nullptr, &mask);
  const Contour a = ExtractContour(mask);
  Contour b(2, a.cols());
  for (int i = 0; i < a.cols(); ++i) b.col(i) = a.col((i + 37) % a.cols());
  const Correspondence c = Correspond(a, b);
  int exact = 0;
  for (int i = 0; i < a.cols(); ++i) {
    exact += c.corrected[i] == ((i - 37) % a.cols() + a.cols()) % a.cols();
  }
  EXPECT_GE(exact, a.cols() - 2);
  // Final matches are sub-sample and smoothed: within a third of a spacing.
  EXPECT_LT((c.target_points - a).cwiseAbs().maxCoeff(), Perimeter(a) / a.cols() / 3);
}

// Described contours (shape contexts computed once, as in sequences) give
// exactly the plain result, for Correspond and CorrespondNear.
TEST(Correspondence, DescribedContoursGiveTheSameMatches) {
  puppet::SequenceOptions o;
  o.motion = "kick";
  o.frames = 6;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  cv::Mat ma, mb;
  puppet::RenderPose(seq.poses[1], o.render, nullptr, &ma);
  puppet::RenderPose(seq.poses[5], o.render, nullptr, &mb);
  const Contour a = ExtractContour(ma), b = ExtractContour(mb);
  const Correspondence plain = Correspond(a, b);
  const Correspondence described = Correspond(Describe(a), Describe(b));
  EXPECT_EQ(plain.corrected, described.corrected);
  EXPECT_EQ((plain.target_points - described.target_points).cwiseAbs().maxCoeff(), 0.0);
  const Correspondence near_plain = CorrespondNear(a, b, plain.corrected);
  const Correspondence near_described = CorrespondNear(Describe(a), Describe(b), plain.corrected);
  EXPECT_EQ((near_plain.target_arc - near_described.target_arc).cwiseAbs().maxCoeff(), 0.0);
  // Histograms from other options are refused.
  CorrespondenceOptions image;
  image.shape_context.angles = ShapeContextOptions::Angles::kImage;
  EXPECT_THROW(Correspond(Describe(a), Describe(b), image), CheckError);
}

TEST(TurningAngles, CircleAndSquareMatchClosedForms) {
  // A circle of n points turns 2π span / n at every point and every scale
  // (the smoothed circle is a smaller circle).
  const int n = 64;
  Contour circle(2, n);
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * std::numbers::pi * i / n;
    circle.col(i) = Eigen::Vector2d(50 + 20 * std::cos(phi), 50 + 20 * std::sin(phi));
  }
  ASSERT_GT(SignedArea2(circle), 0);
  const TurningMatrix turn = TurningAngles(circle, 2, 3);
  for (int i = 0; i < n; ++i) {
    for (int s = 0; s < 3; ++s) EXPECT_NEAR(turn(i, s), 2 * std::numbers::pi * (2 << s) / n, 1e-9);
  }
  // Reversed, it turns the other way.
  EXPECT_NEAR(TurningAngles(circle.rowwise().reverse(), 2, 1)(5, 0), -turn(5, 0), 1e-9);
  // A square of 4 x 10 points: a straight side does not turn; the smoothing
  // rounds each corner over its neighbours, and at span 1 the turns are the
  // exterior angles of the smoothed polygon, a full turn in all.
  Contour square(2, 40);
  for (int k = 0; k < 10; ++k) {
    square.col(k) = Eigen::Vector2d(k, 0);
    square.col(10 + k) = Eigen::Vector2d(10, k);
    square.col(20 + k) = Eigen::Vector2d(10 - k, 10);
    square.col(30 + k) = Eigen::Vector2d(0, 10 - k);
  }
  const TurningMatrix sq = TurningAngles(square, 1, 1);
  EXPECT_NEAR(sq(5, 0), 0.0, 1e-9);
  EXPECT_NEAR(sq.col(0).sum(), 2 * std::numbers::pi, 1e-9);
  for (int corner : {0, 10, 20, 30}) {
    EXPECT_NEAR(sq(corner, 0), sq(10, 0), 1e-9);
    EXPECT_GT(sq(corner, 0), sq(corner + 1, 0));
    EXPECT_NEAR(sq(corner + 1, 0), sq(CyclicIndex(corner - 1, 40), 0), 1e-9);
  }
}

// The turning term pins points that shape contexts let slide: on pairs 5
// frames apart it raises the final accuracy (docs/paper-map.md).
TEST(TurningAngles, TermRaisesAccuracyFiveFramesApart) {
  double with = 0, without = 0;
  const std::vector<FigurePair> pairs =
      FigurePairs({"jumpingjack", "squat", "bend", "kick"}, {3, 9}, 5, 15);
  CorrespondenceOptions off;
  off.turning_weight = 0;
  for (const FigurePair& p : pairs) {
    with += MatchAccuracy(Correspond(p.a, p.b).target_arc, p.truth, p.b.points);
    without += MatchAccuracy(Correspond(p.a, p.b, off).target_arc, p.truth, p.b.points);
  }
  const double n = static_cast<double>(pairs.size());
  EXPECT_GE(with / n, without / n + 0.02) << "with " << with / n << " without " << without / n;
}

// Colours are sampled inside the outline: a disc of one colour on another
// background reads the disc's colour at every point and depth (the
// shallowest, 1.5 px in, may take a little of the pixels the outline
// crosses); a disc whose left half is another colour reads it on the left.
TEST(Appearance, SamplesInsideTheOutline) {
  cv::Mat mask = cv::Mat::zeros(120, 120, CV_8UC1);
  cv::circle(mask, cv::Point(60, 60), 40, cv::Scalar(255), -1);
  cv::Mat image(120, 120, CV_8UC3, cv::Scalar(255, 255, 255));  // white background
  image.setTo(cv::Scalar(200, 0, 0), mask);                     // blue disc
  const cv::Mat left = mask.clone();
  left.colRange(60, 120).setTo(0);
  image.setTo(cv::Scalar(0, 0, 200), left);  // red left half
  const Contour c = ExtractContour(mask, {.points = 120});
  const Eigen::MatrixXd f = ContourAppearance(c, image);
  ASSERT_EQ(f.rows(), 120);
  ASSERT_EQ(f.cols(), 9);
  for (int i = 0; i < 120; ++i) {
    const double x = c(0, i);
    if (std::abs(x - 60) < 8) continue;  // the seam
    for (int d = 0; d < 3; ++d) {
      const Eigen::Vector3d bgr = f.row(i).segment<3>(3 * d).transpose();
      const Eigen::Vector3d want =
          x < 60 ? Eigen::Vector3d(0, 0, 200.0 / 255) : Eigen::Vector3d(200.0 / 255, 0, 0);
      EXPECT_LT((bgr - want).norm(), d == 0 ? 0.15 : 0.05) << "point " << i << " depth " << d;
    }
  }
}

// A walking figure's mask jittered by ±2 px, its image the clean figure in
// white on black: read on the contour smoothed over a sample, the colours
// just inside the outline are the figure's more often than read on the
// jittered points themselves, whose bumps put the shallowest sample in the
// background (measure correspondence with ±2 px jitter: 5-apart pairs 0.820
// -> 0.830).
TEST(Appearance, SmoothedOutlineReadsInsideTheFigure) {
  puppet::SequenceOptions o;
  o.motion = "walk";
  o.frames = 12;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  double raw = 0, smoothed = 0;
  for (int t : {2, 6, 10}) {
    cv::Mat mask;
    puppet::RenderPose(seq.poses[t], o.render, nullptr, &mask);
    cv::Mat figure;
    cv::cvtColor(mask, figure, cv::COLOR_GRAY2BGR);
    const Contour c = ExtractContour(JitterMaskBoundary(mask, 2.0, 5u + t));
    // Mean brightness of the shallowest samples (1.5 px in): 1 inside.
    raw += ContourAppearance(c, figure, {1.5}, 0).mean();
    smoothed += ContourAppearance(c, figure, {1.5}, 1.0).mean();
  }
  // Measured: 3.6% of the brightness missing on the points as they are,
  // 3.0% on the smoothed contour.
  EXPECT_LE(1 - smoothed / 3, 0.9 * (1 - raw / 3))
      << "raw " << raw / 3 << " smoothed " << smoothed / 3;
}

// A disc whose colours turn by 6 samples between two frames: the shapes are
// the same, so the masks alone match every point to itself; the colours
// find the turn.
TEST(Appearance, RecoversATurnTheShapesCannotSee) {
  cv::Mat mask = cv::Mat::zeros(160, 160, CV_8UC1);
  cv::circle(mask, cv::Point(80, 80), 60, cv::Scalar(255), -1);
  const int n = 100;
  const Contour c = ExtractContour(mask, {.points = n});
  auto paint = [&](double turn) {
    cv::Mat image(160, 160, CV_8UC3, cv::Scalar(0, 0, 0));
    for (int y = 0; y < 160; ++y) {
      for (int x = 0; x < 160; ++x) {
        if (!mask.at<uchar>(y, x)) continue;
        const double a = std::atan2(y - 80.0, x - 80.0) - turn;
        image.at<cv::Vec3b>(y, x) =
            cv::Vec3b(cv::saturate_cast<uchar>(127 + 120 * std::cos(a)),
                      cv::saturate_cast<uchar>(127 + 120 * std::sin(a)),
                      cv::saturate_cast<uchar>(127 + 120 * std::cos(2 * a)));
      }
    }
    return image;
  };
  const double spacing_angle = 2 * std::numbers::pi / n;
  DescribedContour a = Describe(c), b = Describe(c);
  a.appearance = ContourAppearance(c, paint(0));
  b.appearance = ContourAppearance(c, paint(6 * spacing_angle));
  // Where does point i's material go: the contour's orientation decides the
  // sign of the turn in sample indices.
  const double angle0 = std::atan2(c(1, 0) - 80, c(0, 0) - 80),
               angle1 = std::atan2(c(1, 1) - 80, c(0, 1) - 80);
  const int step = std::remainder(angle1 - angle0, 2 * std::numbers::pi) > 0 ? 6 : -6;
  // Each point's match, in samples past the point itself.
  auto offsets = [&](const Correspondence& r) {
    const Eigen::VectorXd arc = ArcLengths(c);
    const double perimeter = Perimeter(c), spacing = perimeter / n;
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      out(i) = std::remainder(r.target_arc(i) - arc(i), perimeter) / spacing;
    }
    return out;
  };
  CorrespondenceOptions masks_alone, heavy;
  masks_alone.appearance_weight = 0;
  heavy.appearance_weight = 30;
  // Masks alone: every point on itself.
  EXPECT_LT(offsets(Correspond(a, b, masks_alone)).cwiseAbs().maxCoeff(), 0.5);
  // The shape contexts (angles in the image frame) resist a turn: at the
  // default weight the colours bring the matches 5 of the 6 samples, a
  // heavier weight all 6.
  const Eigen::VectorXd by_default = offsets(Correspond(a, b)),
                        by_heavy = offsets(Correspond(a, b, heavy));
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(by_default(i), step * 5.0 / 6.0, 0.6) << "point " << i;
    EXPECT_NEAR(by_heavy(i), step, 0.5) << "point " << i;
  }
}

// On the figure's frames the colours pin what the outline does not show:
// arms swinging along the torso, thighs folding onto the calves
// (docs/paper-map.md). Consecutive frames of the jumping jack and the squat
// (0.991 against 0.958 with masks alone when set; on the walk and the kick
// the alignment's gaps now take most of what the colours did).
TEST(Appearance, ColoursRaiseAccuracyOnConsecutiveFrames) {
  double with = 0, without = 0;
  std::vector<FigurePair> pairs = FigurePairs({"squat", "jumpingjack"}, {2, 7, 12}, 1, 16);
  for (FigurePair& p : pairs) {
    without += MatchAccuracy(Correspond(p.a, p.b).target_arc, p.truth, p.b.points);
    p.a.appearance = ContourAppearance(p.a.points, p.image_a);
    p.b.appearance = ContourAppearance(p.b.points, p.image_b);
    with += MatchAccuracy(Correspond(p.a, p.b).target_arc, p.truth, p.b.points);
  }
  const double n = static_cast<double>(pairs.size());
  EXPECT_GE(with / n, without / n + 0.02) << "with " << with / n << " without " << without / n;
}

// Mean final accuracy, and fraction of points on the other side's limb,
// over `pairs` matched with their frames' colours: with the default options
// and with `other`.
struct Compared {
  double accuracy = 0, other_accuracy = 0, swapped = 0, other_swapped = 0;
};
Compared CompareWithColours(std::vector<FigurePair>* pairs, const CorrespondenceOptions& other) {
  Compared c;
  for (FigurePair& p : *pairs) {
    p.a.appearance = ContourAppearance(p.a.points, p.image_a);
    p.b.appearance = ContourAppearance(p.b.points, p.image_b);
    const Eigen::VectorXd mine = Correspond(p.a, p.b).target_arc,
                          theirs = Correspond(p.a, p.b, other).target_arc;
    c.accuracy += MatchAccuracy(mine, p.truth, p.b.points);
    c.other_accuracy += MatchAccuracy(theirs, p.truth, p.b.points);
    c.swapped += SwapFraction(mine, p.truth, p.b.points);
    c.other_swapped += SwapFraction(theirs, p.truth, p.b.points);
  }
  const double n = static_cast<double>(pairs->size());
  c.accuracy /= n, c.other_accuracy /= n, c.swapped /= n, c.other_swapped /= n;
  return c;
}

// The default options without the crossed-limbs step.
CorrespondenceOptions KeepingLimbs() {
  CorrespondenceOptions o;
  o.swap_limbs = false;
  return o;
}

// Walking and running frames five apart, where the legs pass each other
// (the back leg becomes the front one, or the lower legs cross inside one
// blob): the crossed-limbs step realigns the legs swapped, and fewer points
// land on the other leg's material (match/crossed_limbs.h): 0.675 against
// 0.472, and 2.5% against 19.6% of the points on the other leg, when set.
TEST(CrossedLimbs, WalkAndRunFramesApartMatchBetter) {
  std::vector<FigurePair> pairs = FigurePairs({"walk", "run"}, {1, 9, 13}, 5, 19);
  const Compared c = CompareWithColours(&pairs, KeepingLimbs());
  EXPECT_GE(c.accuracy, c.other_accuracy + 0.10)
      << "with " << c.accuracy << " without " << c.other_accuracy;
  EXPECT_LE(c.swapped, 0.5 * c.other_swapped)
      << "on the other leg: " << c.swapped << " against " << c.other_swapped;
}

// Where no limbs cross (the squat, the wave, the bend five frames apart)
// the step leaves the matches as they were, or nearly (0.931 both, when
// set).
TEST(CrossedLimbs, OtherMotionsKeepTheirAccuracy) {
  std::vector<FigurePair> pairs = FigurePairs({"squat", "wave", "bend"}, {1, 9}, 5, 15);
  const Compared c = CompareWithColours(&pairs, KeepingLimbs());
  EXPECT_GE(c.accuracy, c.other_accuracy - 0.005)
      << "with " << c.accuracy << " without " << c.other_accuracy;
}

// The jumping jack five apart, arms out on one frame and raised beside the
// head on the other: the head and the hands share their skin colour, and
// splits where the raised arms meet the head exchanged a hand with the
// head. With the top quarter of the outline left without splits the step
// keeps the matches as they were (0.851 with the default, 0.832 with every
// root tried, 0.851 without the step, when set).
TEST(CrossedLimbs, RaisedHandsAreNotSwappedWithTheHead) {
  std::vector<FigurePair> pairs = FigurePairs({"jumpingjack"}, {1, 5, 13}, 5, 23);
  CorrespondenceOptions every_root;
  every_root.limbs.skip_top = 0;
  const Compared c = CompareWithColours(&pairs, every_root);
  EXPECT_GE(c.accuracy, c.other_accuracy + 0.01)
      << "top quarter skipped " << c.accuracy << ", every root " << c.other_accuracy;
  const Compared kept = CompareWithColours(&pairs, KeepingLimbs());
  EXPECT_GE(kept.accuracy, kept.other_accuracy - 0.005)
      << "with the step " << kept.accuracy << ", without " << kept.other_accuracy;
}

// Two frames of one video five apart are held by their colours; the
// refinement round's TPS pull (made for one pose on two bodies) moves their
// matches off, so with colours it is skipped unless asked for.
TEST(Appearance, FramesApartMatchBetterWithoutTheRefinementRound) {
  std::vector<FigurePair> pairs = FigurePairs({"walk", "squat", "kick"}, {3, 9}, 5, 15);
  CorrespondenceOptions refine;
  refine.refine_with_appearance = true;
  // Measured: 0.805 without the round, 0.777 with it.
  const Compared c = CompareWithColours(&pairs, refine);
  EXPECT_GE(c.accuracy, c.other_accuracy + 0.01)
      << "without " << c.accuracy << " with " << c.other_accuracy;
}

// A slit cut up into a block (two legs that have parted) adds its two sides
// to b's outline; a does not show them. Every point of a lies on b's outline
// where it was, and the alignment reaches it only by skipping the slit's
// sides in one step: without gaps it spreads a's points over them. (Along
// the block's straight sides shape contexts place points only to a spacing
// or two, hence the tolerance of 2.5.)
TEST(AlignmentGaps, SkipTheMaterialTheOtherContourDoesNotShow) {
  cv::Mat ma = cv::Mat::zeros(240, 160, CV_8UC1);
  cv::rectangle(ma, cv::Rect(40, 20, 80, 200), cv::Scalar(255), -1);
  cv::Mat mb = ma.clone();
  const cv::Rect slit(78, 160, 5, 60);
  cv::rectangle(mb, slit, cv::Scalar(0), -1);
  const Contour a = ExtractContour(ma), b = ExtractContour(mb);
  const Eigen::VectorXd arc_b = ArcLengths(b);
  const double spacing = Perimeter(b) / static_cast<double>(b.cols());
  struct Outcome {
    double accuracy;
    int on_slit;  // matches on the slit's sides, above its mouth (a's two points in
                  // the mouth may go there)
  };
  auto run = [&](const CorrespondenceOptions& options) {
    const Correspondence c = Correspond(a, b, options);
    Outcome out{0, 0};
    for (int i = 0; i < a.cols(); ++i) {
      const double truth = ProjectToPolygon(b, arc_b, a.col(i), 0, static_cast<int>(b.cols()));
      double d = std::abs(c.target_arc(i) - truth);
      d = std::min(d, Perimeter(b) - d);
      if (d <= 2.5 * spacing) out.accuracy += 1.0 / static_cast<double>(a.cols());
      const Eigen::Vector2d p = c.target_points.col(i);
      if (p.x() > slit.x - 2 && p.x() < slit.x + slit.width + 1 && p.y() > slit.y - 1 &&
          p.y() < slit.y + slit.height - 3) {
        ++out.on_slit;
      }
    }
    return out;
  };
  CorrespondenceOptions no_gaps;
  no_gaps.gap_open = 0;
  const Outcome with = run({}), without = run(no_gaps);
  EXPECT_LE(with.on_slit, 2);
  EXPECT_GE(without.on_slit, 10);
  EXPECT_GE(with.accuracy, 0.95);
  EXPECT_GE(with.accuracy, without.accuracy + 0.1) << "without gaps " << without.accuracy;
}

struct PairCase {
  const char* motion;
  const char* body_a;
  const char* body_b;
  int frame_a, frame_b;
  double min_accuracy;
};

class CorrespondenceAccuracy : public ::testing::TestWithParam<PairCase> {};

// Guards against regressions on a few pairs; the full table is printed by
// `cmotion measure correspondence`.
TEST_P(CorrespondenceAccuracy, FinalBeatsAssignmentAndMeetsTheFloor) {
  const PairCase& p = GetParam();
  auto contour_of = [](const char* motion, const char* body, int frame, puppet::Pose* pose) {
    puppet::SequenceOptions o;
    o.motion = motion;
    o.body = puppet::BodyPreset(body);
    o.frames = frame + 1;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    cv::Mat mask;
    puppet::RenderPose(seq.poses[frame], o.render, nullptr, &mask);
    *pose = seq.poses[frame];
    return ExtractContour(mask);
  };
  puppet::Pose pa, pb;
  const Contour a = contour_of(p.motion, p.body_a, p.frame_a, &pa);
  const Contour b = contour_of(p.motion, p.body_b, p.frame_b, &pb);
  const CorrespondenceTruth truth = TrueCorrespondence(pa, a, pb, b);
  const Correspondence c = Correspond(a, b);
  const double assigned = MatchAccuracy(ArcOfIndices(c.assignment, b), truth, b);
  const double final_acc = MatchAccuracy(c.target_arc, truth, b);
  EXPECT_GE(final_acc, p.min_accuracy);
  EXPECT_GE(final_acc, assigned);
  // The banded alignment agrees with the search over the whole contour.
  CorrespondenceOptions whole;
  whole.band = 0;
  const Correspondence w = Correspond(a, b, whole);
  EXPECT_NEAR(MatchAccuracy(w.target_arc, truth, b), final_acc, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Pairs, CorrespondenceAccuracy,
                         // Floors 0.015-0.02 under what the method measures (walk 0.939,
                         // jumping jack 0.743, squat across bodies 0.775; the assignment
                         // alone 0.773 / 0.492 / 0.709): a loss of two points fails.
                         ::testing::Values(PairCase{"walk", "adult", "adult", 3, 4, 0.92},
                                           PairCase{"jumpingjack", "child", "child", 2, 7, 0.725},
                                           PairCase{"squat", "adult", "stocky", 5, 5, 0.76}));

}  // namespace
}  // namespace cmotion

namespace cmotion {
namespace {

// Boundary jitter of ±2 px, a small hole and a speck keep the final
// accuracy within 3 points of the clean figure's.
TEST(CorrespondenceNoise, NoisySilhouettesKeepAccuracy) {
  double clean_sum = 0, noisy_sum = 0;
  int pairs = 0;
  for (const char* motion : {"walk", "squat", "wave"}) {
    puppet::SequenceOptions o;
    o.motion = motion;
    o.frames = 12;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    for (int t : {2, 8}) {
      cv::Mat ma, mb;
      puppet::RenderPose(seq.poses[t], o.render, nullptr, &ma);
      puppet::RenderPose(seq.poses[t + 1], o.render, nullptr, &mb);
      auto score = [&](const cv::Mat& a_mask, const cv::Mat& b_mask) {
        const Contour a = ExtractContour(a_mask), b = ExtractContour(b_mask);
        const CorrespondenceTruth truth = TrueCorrespondence(seq.poses[t], a, seq.poses[t + 1], b);
        return MatchAccuracy(Correspond(a, b).target_arc, truth, b);
      };
      cv::Mat na = JitterMaskBoundary(ma, 2.0, 11u + t), nb = JitterMaskBoundary(mb, 2.0, 12u + t);
      // A small hole inside the torso and a speck beside the figure.
      const Eigen::Vector2d torso = seq.poses[t].parts[static_cast<int>(puppet::Part::kTorso)].b;
      cv::circle(na, cv::Point(int(torso.x()), int(torso.y() + 20)), 3, cv::Scalar(0), -1);
      cv::rectangle(nb, cv::Rect(5, 5, 3, 3), cv::Scalar(255), -1);
      clean_sum += score(ma, mb);
      noisy_sum += score(na, nb);
      ++pairs;
    }
  }
  EXPECT_GE(noisy_sum / pairs, clean_sum / pairs - 0.03)
      << "clean " << clean_sum / pairs << " noisy " << noisy_sum / pairs;
}

}  // namespace
}  // namespace cmotion
