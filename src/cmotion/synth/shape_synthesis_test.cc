#include "cmotion/synth/shape_synthesis.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "cmotion/contour/contour.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

Contour Ellipse(int n, double rx, double ry, Eigen::Vector2d c) {
  Contour e(2, n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    e.col(i) = c + Eigen::Vector2d(rx * std::cos(a), ry * std::sin(a));
  }
  return e;
}

const Eigen::Vector2d kNoShift = Eigen::Vector2d::Zero();

Eigen::Matrix2d Rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

// A reference ellipse and a photo ellipse of twice its size, partners at
// the same angles (index i ↔ i).
struct Case {
  Contour ref0 = Ellipse(60, 20, 40, {100, 100});
  Contour photo = Ellipse(60, 40, 80, {300, 200});
  Eigen::VectorXd partner = Eigen::VectorXd::LinSpaced(60, 0, 59);
};

TEST(ShapeSynthesis, FrameZeroIsThePhotoAndATranslationIsScaledByTheHeightRatio) {
  const Case c;
  // The reference's root moves with it (kLever takes the root's shift).
  const Eigen::Vector2d kShift(5, -3);
  for (Synthesis method : {Synthesis::kDisplacement, Synthesis::kLever, Synthesis::kSegments}) {
    ShapeSynthesisOptions o;
    o.method = method;
    const ShapeSynthesizer s(c.photo, c.partner, 60, 2.0, o);
    EXPECT_LT((s.Synthesize(c.ref0, c.ref0, kNoShift) - c.photo).cwiseAbs().maxCoeff(), 1e-9);
    const Contour moved = c.ref0.colwise() + Eigen::Vector2d(5, -3);
    const Contour expect = c.photo.colwise() + Eigen::Vector2d(10, -6);
    EXPECT_LT((s.Synthesize(c.ref0, moved, kShift) - expect).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(ShapeSynthesis, SegmentsRotateThePhotoWithTheReference) {
  // The reference turns rigidly by 0.4 rad about its centre: every segment
  // sees the same rotation, so the photo turns about its own centre, keeps
  // its size, and follows the (scaled) translation of its partners.
  const Case c;
  const Eigen::Vector2d centre(100, 100), photo_centre(300, 200);
  const Contour turned = (Rotation(0.4) * (c.ref0.colwise() - centre)).colwise() + centre;
  ShapeSynthesisOptions o;
  o.method = Synthesis::kSegments;
  const ShapeSynthesizer segments(c.photo, c.partner, 60, 2.0, o);
  const Points2 out = segments.Synthesize(c.ref0, turned, kNoShift);
  const Contour expect =
      (Rotation(0.4) * (c.photo.colwise() - photo_centre)).colwise() + photo_centre;
  EXPECT_LT((out - expect).cwiseAbs().maxCoeff(), 1e-6);
  // Displacement transfer adds the partners' displacements instead, which
  // for a photo twice the size is the same here (a similar figure).
  o.method = Synthesis::kDisplacement;
  const ShapeSynthesizer displacement(c.photo, c.partner, 60, 2.0, o);
  EXPECT_LT((displacement.Synthesize(c.ref0, turned, kNoShift) - expect).cwiseAbs().maxCoeff(),
            1e-9);
}

TEST(ShapeSynthesis, SegmentsKeepThePhotosProportionsWhereDisplacementsDoNot) {
  // The photo is twice as wide as the reference but as tall (ratio 1): a
  // rigid turn of the reference moves the photo's far points by the
  // reference's (smaller) displacements under displacement transfer, which
  // squashes it, while the segments turn it whole. (The pull towards the
  // displacement targets is made weak: at the default 0.05 it outweighs the
  // segments on the contour's lowest modes, the overall proportions.)
  Case c;
  c.photo = Ellipse(60, 40, 40, {300, 200});
  const Eigen::Vector2d centre(100, 100), photo_centre(300, 200);
  const Contour turned = (Rotation(0.5) * (c.ref0.colwise() - centre)).colwise() + centre;
  const Contour expect =
      (Rotation(0.5) * (c.photo.colwise() - photo_centre)).colwise() + photo_centre;
  ShapeSynthesisOptions o;
  o.method = Synthesis::kSegments;
  o.anchor_weight = 1e-4;
  const double seg_err =
      (ShapeSynthesizer(c.photo, c.partner, 60, 1.0, o).Synthesize(c.ref0, turned, kNoShift) -
       expect)
          .colwise()
          .norm()
          .maxCoeff();
  o.method = Synthesis::kDisplacement;
  const double disp_err =
      (ShapeSynthesizer(c.photo, c.partner, 60, 1.0, o).Synthesize(c.ref0, turned, kNoShift) -
       expect)
          .colwise()
          .norm()
          .maxCoeff();
  EXPECT_LT(seg_err, 1.0);   // measured 0.09 px
  EXPECT_GT(disp_err, 5.0);  // measured 9.9 px
}

// A thin closed rectangle hanging from the root (0, 0) down to (0, length),
// sampled uniformly along its outline.
Contour Limb(int n, double length, double width) {
  Contour square(2, 4);
  square << -width / 2, width / 2, width / 2, -width / 2, 0, 0, length, length;
  Contour limb(2, n);
  const Eigen::VectorXd arc = ArcLengths(square);
  const double perimeter = Perimeter(square);
  for (int i = 0; i < n; ++i) limb.col(i) = PointAtArc(square, arc, perimeter * i / n);
  return limb;
}

TEST(ShapeSynthesis, LeverSwingsAPhotosLongerLimbByItsOwnLength) {
  // The photo's limb is 1.5 times the reference's while the bodies' height
  // ratio is 1.2: turning the reference limb about the root must turn the
  // photo's limb about its root (its tip moving 1.5 times as far), where
  // displacement transfer moves it only 1.2 times as far. A shift of the
  // root is scaled by the height ratio.
  const int n = 80;
  const Contour ref0 = Limb(n, 100, 10), photo = 1.5 * ref0;
  const Eigen::VectorXd partner = Eigen::VectorXd::LinSpaced(n, 0, n - 1);
  const Eigen::Vector2d shift(6, -2);
  const Contour ref_t = (Rotation(0.3) * ref0).colwise() + shift;
  const Contour expect = (Rotation(0.3) * photo).colwise() + 1.2 * shift;
  ShapeSynthesisOptions o;
  o.method = Synthesis::kLever;
  const ShapeSynthesizer lever(photo, partner, n, 1.2, o);
  EXPECT_LT((lever.Synthesize(ref0, ref_t, shift) - expect).cwiseAbs().maxCoeff(), 1e-9);
  o.method = Synthesis::kDisplacement;
  const ShapeSynthesizer displacement(photo, partner, n, 1.2, o);
  const double tip_error =
      (displacement.Synthesize(ref0, ref_t, shift) - expect).colwise().norm().maxCoeff();
  EXPECT_GT(tip_error, 8.5);  // 2 sin(0.15) × (150 − 120) px at the tip: 8.97 px
}

// The local length ratios against the lever's limits, in closed form: the
// photo ellipse is twice the reference's, partners at the same angles, so
// every ratio is 2. Within [0.7, 1.5] times a height ratio of 2 all are;
// against a height ratio of 1 (2 > 1.5) or 4 (2 < 2.8) none is. With the
// photo's first 30 points' partners crowded into 15 samples and the other
// 30 spread over 45, measured over one point each side: ratio 4 at points
// 1-29, 1.33 to 2 at the rest; against a height ratio of 1.5 (limits 1.05
// and 2.25) 29 of the 60 are beyond.
TEST(ShapeSynthesis, BeyondLeverLimitsCountsThePointsTheLeverClamps) {
  const Case c;
  EXPECT_EQ(ShapeSynthesizer(c.photo, c.partner, 60, 2.0).BeyondLeverLimits(c.ref0), 0.0);
  EXPECT_EQ(ShapeSynthesizer(c.photo, c.partner, 60, 1.0).BeyondLeverLimits(c.ref0), 1.0);
  EXPECT_EQ(ShapeSynthesizer(c.photo, c.partner, 60, 4.0).BeyondLeverLimits(c.ref0), 1.0);
  Eigen::VectorXd crowded(60);
  for (int i = 0; i < 60; ++i) crowded(i) = i < 30 ? i * 0.5 : 15 + (i - 30) * 1.5;
  ShapeSynthesisOptions o;
  o.lever_window = 1.0 / 60;
  EXPECT_NEAR(ShapeSynthesizer(c.photo, crowded, 60, 1.5, o).BeyondLeverLimits(c.ref0), 29.0 / 60,
              1e-12);
}

// The lever's scale beyond its limits, in closed form: every local length
// ratio of the photo ellipse to the reference's is 2, i.e. 2 / r times the
// height ratio r. A reference moved by D with its root held moves every
// photo point by the scale times D: within the limits (r = 1.6: 1.25) the
// scale is 2; beyond (r = 1.2: 1.67, r = 1: 2) held at 1.5 r (1.8, 1.5)
// with lever_taper 0, and with the default taper of 1 gone back towards r
// by the excess (1.5 - 0.167 = 1.333 times r = 1.6; at 2 times r, r
// itself: 1).
TEST(ShapeSynthesis, BeyondItsLimitsTheLeverGoesBackToTheHeightRatio) {
  const Case c;
  const Eigen::Vector2d d(3, 0);
  const Contour moved = c.ref0.colwise() + d;
  const auto scale = [&](double r, double taper) {
    ShapeSynthesisOptions o;
    o.width_turn = 0;
    o.lever_taper = taper;
    const Points2 p =
        ShapeSynthesizer(c.photo, c.partner, 60, r, o).Synthesize(c.ref0, moved, kNoShift);
    const Points2 shift = p - c.photo;
    EXPECT_LT(shift.row(1).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(shift.row(0).maxCoeff() - shift.row(0).minCoeff(), 1e-9);
    return shift(0, 0) / d.x();
  };
  EXPECT_NEAR(scale(1.6, 1), 2.0, 1e-9);
  EXPECT_NEAR(scale(1.6, 0), 2.0, 1e-9);
  EXPECT_NEAR(scale(1.2, 0), 1.8, 1e-9);
  EXPECT_NEAR(scale(1.0, 0), 1.5, 1e-9);
  EXPECT_NEAR(scale(1.2, 1), 1.2 * (1.5 - (2 / 1.2 - 1.5)), 1e-9);
  EXPECT_NEAR(scale(1.0, 1), 1.0, 1e-9);
}

// A rectangle limb sampled side by side (k points per side, starting at
// its top-left corner), so that two limbs of different widths have their
// points at the same heights: partners i ↔ i.
Contour SidedLimb(int k, double length, double width) {
  Contour limb(2, 4 * k);
  for (int j = 0; j < k; ++j) {
    const double f = static_cast<double>(j) / k;
    limb.col(j) = Eigen::Vector2d(-width / 2 + f * width, 0);
    limb.col(k + j) = Eigen::Vector2d(width / 2, f * length);
    limb.col(2 * k + j) = Eigen::Vector2d(width / 2 - f * width, length);
    limb.col(3 * k + j) = Eigen::Vector2d(-width / 2, length - f * length);
  }
  return limb;
}

TEST(ShapeSynthesis, WidthTurnKeepsAThinnerLimbsOwnWidth) {
  // The reference limb (20 px wide) turns rigidly by 0.3 rad about its rest
  // root; the photo's limb is 10 px wide, points at the same heights. With
  // the lever's scale held at 1, a full width turn carries the photo's side
  // points exactly as the photo limb turned about its own rest root; without
  // it they keep the reference's offsets and the thin limb's sides land
  // 2 sin(0.15) × ~5 px off.
  const int k = 40, n = 4 * k;
  const Contour ref0 = SidedLimb(k, 120, 20), photo = SidedLimb(k, 120, 10);
  const Eigen::VectorXd partner = Eigen::VectorXd::LinSpaced(n, 0, n - 1);
  const double hip = RootTrackOptions().hip_height;
  const Eigen::Vector2d ref_root = RestRoot(ref0, hip), photo_root = RestRoot(photo, hip);
  const Contour ref_t = (Rotation(0.3) * (ref0.colwise() - ref_root)).colwise() + ref_root;
  const Contour expect = (Rotation(0.3) * (photo.colwise() - photo_root)).colwise() + photo_root;
  auto side_error = [&](double width_turn) {
    ShapeSynthesisOptions o;
    o.method = Synthesis::kLever;
    o.lever_min = o.lever_max = 1.0;
    o.width_turn = width_turn;
    const Points2 got =
        ShapeSynthesizer(photo, partner, n, 1.0, o).Synthesize(ref0, ref_t, kNoShift);
    double worst = 0;
    for (int side : {1, 3}) {
      for (int j = k / 5; j < k - k / 5; ++j) {
        worst = std::max(worst, (got.col(side * k + j) - expect.col(side * k + j)).norm());
      }
    }
    return worst;
  };
  EXPECT_LT(side_error(1.0), 1e-9);
  EXPECT_GT(side_error(0.0), 1.2);
  // Half the turn leaves half the error.
  EXPECT_NEAR(side_error(0.5), 0.5 * side_error(0.0), 1e-9);
}

TEST(ShapeSynthesis, TrackRootFollowsRigidMotionsExactly) {
  // Every distance to the root is kept by a rigid motion, so the tracked
  // root is frame 0's root carried by it: a translation, then a turn about
  // a point away from the root.
  const Contour c = Limb(60, 120, 40).colwise() + Eigen::Vector2d(300, 40);
  const std::vector<Eigen::Vector2d> none = TrackRoot({c});
  ASSERT_EQ(none.size(), 1u);
  // Frame 0: the median of the points' x and 0.55 of the height above the
  // lowest point.
  std::vector<double> xs(c.row(0).begin(), c.row(0).end());
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(none[0].x(), xs[xs.size() / 2], 1e-9);
  EXPECT_NEAR(none[0].y(), 160 - 0.55 * 120, 1e-9);
  const Eigen::Vector2d pivot(30, -50), move(9, 4);
  const Contour moved = c.colwise() + move;
  const Contour turned = (Rotation(0.25) * (c.colwise() - pivot)).colwise() + pivot;
  const std::vector<Eigen::Vector2d> root = TrackRoot({c, moved, turned});
  ASSERT_EQ(root.size(), 3u);
  EXPECT_LT((root[1] - (root[0] + move)).norm(), 1e-6);
  EXPECT_LT((root[2] - (pivot + Rotation(0.25) * (root[0] - pivot))).norm(), 1e-6);
}

TEST(ShapeSynthesis, TrackRootFindsTheFiguresHipThroughItsMotion) {
  // The figure generator's adult walking and squatting, its frame-0 contour
  // points followed as material (true trajectories): the tracked root's
  // displacement against the true root's (the hip), in contour heights.
  for (const std::string motion : {"walk", "squat"}) {
    puppet::SequenceOptions o;
    o.motion = motion;
    o.frames = 24;
    o.timing.travel = 0.5;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    cv::Mat mask;
    puppet::RenderPose(seq.poses[0], o.render, nullptr, &mask);
    const Contour c0 = ExtractContour(mask);
    std::vector<Points2> paths(o.frames, Points2(2, c0.cols()));
    for (Eigen::Index i = 0; i < c0.cols(); ++i) {
      const puppet::Material m = seq.poses[0].MaterialOnBoundary(c0.col(i));
      for (int t = 0; t < o.frames; ++t) paths[t].col(i) = seq.poses[t].PointOf(m);
    }
    const std::vector<Eigen::Vector2d> root = TrackRoot(paths);
    const double height = ContourHeight(c0);
    double worst = 0, drop = 0;
    for (int t = 1; t < o.frames; ++t) {
      const Eigen::Vector2d truth = seq.poses[t].root - seq.poses[0].root;
      worst = std::max(worst, (root[t] - root[0] - truth).norm() / height);
      drop = std::max(drop, truth.norm() / height);
    }
    // Measured: walk 0.006 (the root travels 0.30), squat 0.070 (it drops
    // 0.24; the folding legs are tracked short of the hip's full drop).
    EXPECT_LT(worst, motion == std::string("walk") ? 0.02 : 0.10) << motion;
    EXPECT_LT(worst, 0.5 * drop) << motion;  // far better than a root held still
  }
}

}  // namespace
}  // namespace cmotion
