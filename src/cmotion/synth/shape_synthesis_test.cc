#include "cmotion/synth/shape_synthesis.h"

#include <cmath>

#include <gtest/gtest.h>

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
  for (Synthesis method : {Synthesis::kDisplacement, Synthesis::kSegments}) {
    ShapeSynthesisOptions o;
    o.method = method;
    const ShapeSynthesizer s(c.photo, c.partner, 60, 2.0, o);
    EXPECT_LT((s.Synthesize(c.ref0, c.ref0) - c.photo).cwiseAbs().maxCoeff(), 1e-9);
    const Contour moved = c.ref0.colwise() + Eigen::Vector2d(5, -3);
    const Contour expect = c.photo.colwise() + Eigen::Vector2d(10, -6);
    EXPECT_LT((s.Synthesize(c.ref0, moved) - expect).cwiseAbs().maxCoeff(), 1e-9);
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
  const Points2 out = segments.Synthesize(c.ref0, turned);
  const Contour expect =
      (Rotation(0.4) * (c.photo.colwise() - photo_centre)).colwise() + photo_centre;
  EXPECT_LT((out - expect).cwiseAbs().maxCoeff(), 1e-6);
  // Displacement transfer adds the partners' displacements instead, which
  // for a photo twice the size is the same here (a similar figure).
  o.method = Synthesis::kDisplacement;
  const ShapeSynthesizer displacement(c.photo, c.partner, 60, 2.0, o);
  EXPECT_LT((displacement.Synthesize(c.ref0, turned) - expect).cwiseAbs().maxCoeff(), 1e-9);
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
      (ShapeSynthesizer(c.photo, c.partner, 60, 1.0, o).Synthesize(c.ref0, turned) - expect)
          .colwise()
          .norm()
          .maxCoeff();
  o.method = Synthesis::kDisplacement;
  const double disp_err =
      (ShapeSynthesizer(c.photo, c.partner, 60, 1.0, o).Synthesize(c.ref0, turned) - expect)
          .colwise()
          .norm()
          .maxCoeff();
  EXPECT_LT(seg_err, 1.0);   // measured 0.09 px
  EXPECT_GT(disp_err, 5.0);  // measured 9.9 px
}

}  // namespace
}  // namespace cmotion
