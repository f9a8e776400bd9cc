#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/error.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/fill.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion {
namespace {

struct Figure {
  cv::Mat image, mask;
  Contour contour;
};

Figure MakeFigure(const char* motion = "wave", int frame = 3) {
  puppet::SequenceOptions o;
  o.motion = motion;
  o.frames = frame + 1;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  Figure f;
  puppet::RenderPose(seq.poses[frame], o.render, &f.image, &f.mask);
  ContourOptions co;
  co.points = 200;
  f.contour = ExtractContour(f.mask, co);
  return f;
}

Eigen::Matrix2d Rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

TEST(Triangulate, ContourPointsAreVerticesAndAnglesAreBounded) {
  const Figure f = MakeFigure();
  const TriangleMesh mesh = TriangulateContour(f.contour);
  ASSERT_EQ(mesh.boundary_handles, 200);
  EXPECT_LT((mesh.vertices.leftCols(200) - f.contour).norm(), 1e-12);
  EXPECT_GT(mesh.vertices.cols(), 200);
  EXPECT_GE(MinimumAngleDegrees(mesh), 20.0);
  // The triangles tile the polygon: their areas sum to its area, all positive.
  double total = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector2d a = mesh.vertices.col(mesh.triangles(0, t)),
                          b = mesh.vertices.col(mesh.triangles(1, t)),
                          c = mesh.vertices.col(mesh.triangles(2, t));
    const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    EXPECT_GT(area2, 0);
    total += 0.5 * area2;
  }
  EXPECT_NEAR(total, 0.5 * SignedArea2(f.contour), 1e-6 * total);
}

TEST(Triangulate, DegenerateContourIsAnInputError) {
  Contour line(2, 4);
  line << 0, 1, 2, 3, 0, 0, 0, 0;
  EXPECT_THROW(TriangulateContour(line), InputError);
}

// Both steps reproduce a rigid motion of the handles exactly.
TEST(Arap, RigidMotionOfAllHandlesIsReproduced) {
  const Figure f = MakeFigure();
  const TriangleMesh mesh = TriangulateContour(f.contour);
  std::vector<int> handles(mesh.boundary_handles);
  for (int i = 0; i < mesh.boundary_handles; ++i) handles[i] = i;
  const ArapDeformer arap(mesh, handles);
  const Eigen::Matrix2d r = Rotation(0.4);
  const Eigen::Vector2d t(13, -7);
  const Points2 moved = (r * mesh.vertices).colwise() + t;
  const Points2 targets = moved.leftCols(mesh.boundary_handles);
  EXPECT_LT((arap.SolveSimilarity(targets) - moved).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((arap.Solve(targets) - moved).cwiseAbs().maxCoeff(), 1e-6);
}

// One triangle, two handles: its free vertex follows the rigid motion that
// the handles' edge makes (a closed form: the triangle stays congruent).
TEST(Arap, OneTriangleFollowsItsHandleEdge) {
  TriangleMesh tri;
  tri.vertices.resize(2, 3);
  tri.vertices << 0, 10, 3, 0, 0, 6;
  tri.triangles.resize(3, 1);
  tri.triangles << 0, 1, 2;
  const ArapDeformer arap(tri, {0, 1});
  const Eigen::Matrix2d r = Rotation(-1.1);
  Points2 targets(2, 2);
  targets.col(0) = r * tri.vertices.col(0) + Eigen::Vector2d(5, 5);
  targets.col(1) = r * tri.vertices.col(1) + Eigen::Vector2d(5, 5);
  const Points2 out = arap.Solve(targets);
  const Eigen::Vector2d expected = r * tri.vertices.col(2) + Eigen::Vector2d(5, 5);
  EXPECT_LT((out.col(2) - expected).norm(), 1e-6);
}

// Two triangles (a square split by its diagonal), two opposite corners as
// handles pulled apart along the diagonal: by symmetry the free corners stay
// on the perpendicular bisector, and the edge step leaves the handles
// between their rest and target distances.
TEST(Arap, TwoTrianglesStretchSymmetrically) {
  TriangleMesh sq;
  sq.vertices.resize(2, 4);
  sq.vertices << 0, 1, 1, 0, 0, 0, 1, 1;
  sq.triangles.resize(3, 2);
  sq.triangles << 0, 0, 1, 2, 2, 3;
  ArapOptions o;
  o.handle_weight = 1e6;
  const ArapDeformer arap(sq, {0, 2}, o);
  Points2 targets(2, 2);
  targets << -0.5, 1.5, -0.5, 1.5;  // the diagonal stretched to 2x
  const Points2 out = arap.Solve(targets);
  EXPECT_LT((out.col(0) - targets.col(0)).norm(), 1e-4);
  EXPECT_LT((out.col(2) - targets.col(1)).norm(), 1e-4);
  // Free corners symmetric about the diagonal's midpoint and on the bisector.
  const Eigen::Vector2d mid(0.5, 0.5);
  EXPECT_LT((out.col(1) - mid + (out.col(3) - mid)).norm(), 1e-9);
  EXPECT_NEAR((out.col(1) - mid).dot(Eigen::Vector2d(1, 1)), 0.0, 1e-9);
  // Rotations are identity by symmetry, so the free corners minimize
  // |v1 - v0 - (1,0)|² + |v2 - v1 - (0,1)|² + ... : they stay at the rest
  // offsets from the midpoint (the closed form of step 2 here).
  EXPECT_LT((out.col(1) - Eigen::Vector2d(1, 0)).norm(), 1e-4);
}

// Weights of one are the plain deformer, bit for bit; a soft interior
// handle pulled away from where the contour puts it moves part of the way,
// farther the firmer it is, and a firm one reaches its target.
TEST(Arap, HandleWeightsSoftenInteriorTargets) {
  const Figure f = MakeFigure();
  const TriangleMesh mesh = TriangulateContour(f.contour);
  const int n = mesh.boundary_handles;
  ASSERT_GT(mesh.vertices.cols(), n + 10);
  std::vector<int> contour(n);
  for (int i = 0; i < n; ++i) contour[i] = i;
  const Eigen::Matrix2d r = Rotation(0.2);
  const Points2 moved = (r * mesh.vertices).colwise() + Eigen::Vector2d(4, 2);
  const ArapDeformer plain(mesh, contour);
  const ArapDeformer ones(mesh, contour, std::vector<double>(n, 1.0));
  EXPECT_EQ(plain.Solve(moved.leftCols(n)), ones.Solve(moved.leftCols(n)));

  // The interior vertex farthest from the contour, pulled 6 px sideways.
  int inner = n;
  double deepest = -1;
  for (int v = n; v < mesh.vertices.cols(); ++v) {
    const double d =
        (mesh.vertices.leftCols(n).colwise() - mesh.vertices.col(v)).colwise().norm().minCoeff();
    if (d > deepest) deepest = d, inner = v;
  }
  std::vector<int> handles = contour;
  handles.push_back(inner);
  Points2 targets(2, n + 1);
  targets.leftCols(n) = moved.leftCols(n);
  targets.col(n) = moved.col(inner) + Eigen::Vector2d(6, 0);
  const auto reach = [&](double weight) {
    std::vector<double> w(n, 1.0);
    w.push_back(weight);
    const ArapDeformer arap(mesh, handles, w);
    const Points2 out = arap.Solve(targets);
    // The contour stays where its firm handles are.
    EXPECT_LT((out.leftCols(n) - moved.leftCols(n)).cwiseAbs().maxCoeff(), 0.05);
    return (out.col(inner) - moved.col(inner)).x();
  };
  const double soft = reach(0.001), middle = reach(0.05), firm = reach(1.0);
  EXPECT_GT(soft, 0.0);
  EXPECT_LT(soft, middle);
  EXPECT_LT(middle, firm);
  EXPECT_NEAR(firm, 6.0, 0.1);
}

TEST(Texture, IdentityDeformationReproducesThePhoto) {
  const Figure f = MakeFigure();
  const TriangleMesh mesh = TriangulateContour(f.contour);
  const cv::Mat out = RenderTexture(f.image, mesh, mesh.vertices, f.image.size());
  ASSERT_EQ(out.type(), CV_8UC4);
  cv::Mat alpha;
  cv::extractChannel(out, alpha, 3);
  cv::Mat covered = alpha > 127;
  EXPECT_GT(CompareMasks(covered, f.mask).iou, 0.95);
  // Inside the eroded mask the colours are the photo's.
  cv::Mat inner;
  cv::erode(f.mask, inner, cv::Mat(), {-1, -1}, 2);
  cv::Mat bgr;
  cv::cvtColor(out, bgr, cv::COLOR_BGRA2BGR);
  const auto e = TextureError(bgr, f.image, inner, inner);
  ASSERT_TRUE(e.has_value());
  // Colour is sampled at each pixel's centre: the photo's own pixels.
  EXPECT_LT(*e, 0.01);  // measured 0
}

TEST(Texture, TranslationMovesTheTexture) {
  const Figure f = MakeFigure();
  const TriangleMesh mesh = TriangulateContour(f.contour);
  const Points2 moved = mesh.vertices.colwise() + Eigen::Vector2d(20, 0);
  const cv::Mat out = RenderTexture(f.image, mesh, moved, f.image.size());
  cv::Mat shifted_mask = cv::Mat::zeros(f.mask.size(), CV_8UC1);
  f.mask(cv::Rect(0, 0, f.mask.cols - 20, f.mask.rows))
      .copyTo(shifted_mask(cv::Rect(20, 0, f.mask.cols - 20, f.mask.rows)));
  cv::Mat alpha;
  cv::extractChannel(out, alpha, 3);
  cv::Mat covered = alpha > 127;
  EXPECT_GT(CompareMasks(covered, shifted_mask).iou, 0.95);
}

// A checked floor under a smooth sky, a person-shaped hole across both.
struct Scene {
  cv::Mat truth, hole, cut;
};
Scene MakeScene() {
  Scene s;
  s.truth = cv::Mat(240, 200, CV_8UC3);
  for (int y = 0; y < s.truth.rows; ++y)
    for (int x = 0; x < s.truth.cols; ++x) {
      const bool floor = y >= 140;
      const bool dark = ((x / 10) + (y / 10)) % 2 == 0;
      s.truth.at<cv::Vec3b>(y, x) = floor
                                        ? (dark ? cv::Vec3b(60, 90, 120) : cv::Vec3b(150, 170, 190))
                                        : cv::Vec3b(static_cast<uchar>(200 - y / 2), 180, 160);
    }
  s.hole = cv::Mat::zeros(s.truth.size(), CV_8UC1);
  cv::ellipse(s.hole, cv::Point(100, 130), cv::Size(18, 50), 0, 0, 360, cv::Scalar(255), -1);
  s.cut = s.truth.clone();
  s.cut.setTo(cv::Scalar::all(0), s.hole);
  return s;
}

// The fill depends on PatchMatch's random start (on this scene, seeds 1-12
// measured 25.6-33.7 dB with four starts at the coarsest level, 23.2-33.5
// with one: the checks lining up or not): every seed beats the smooth fill,
// and their mean by far.
TEST(FillHole, ContinuesAPatternThatSmoothInpaintingSmears) {
  const Scene s = MakeScene();
  cv::Mat smooth;
  cv::inpaint(s.cut, s.hole, smooth, 5, cv::INPAINT_TELEA);
  const double telea = PsnrInside(smooth, s.truth, s.hole);
  double sum = 0, scaled_sum = 0;
  constexpr int kSeeds = 6;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    FillOptions options;
    options.seed = static_cast<std::uint64_t>(seed);
    const cv::Mat filled = FillHole(s.cut, s.hole, options);
    const double ours = PsnrInside(filled, s.truth, s.hole);
    EXPECT_GT(ours, telea + 2.0) << "seed " << seed << ": " << ours << " vs " << telea;
    sum += ours;
    // Outside the hole the image is untouched.
    cv::Mat outside;
    cv::absdiff(filled, s.cut, outside);
    outside.setTo(cv::Scalar::all(0), s.hole);
    EXPECT_EQ(cv::norm(outside, cv::NORM_INF), 0.0);
    // A hole too large to refine at full size (as a large photo's is) is
    // filled at a coarser level and scaled up into it: softer, still the
    // pattern.
    options.most_refined = 1000;
    scaled_sum += PsnrInside(FillHole(s.cut, s.hole, options), s.truth, s.hole);
  }
  RecordProperty("psnr", std::to_string(sum / kSeeds) + " mean, scaled " +
                             std::to_string(scaled_sum / kSeeds) + ", telea " +
                             std::to_string(telea));
  EXPECT_GT(sum / kSeeds, telea + 6.0);
  EXPECT_GT(scaled_sum / kSeeds, telea + 3.0);
}

TEST(FillHole, IsTheSameForASeedAndLeavesAnImageWithoutAHoleAlone) {
  const Scene s = MakeScene();
  EXPECT_EQ(cv::norm(FillHole(s.cut, s.hole), FillHole(s.cut, s.hole), cv::NORM_INF), 0.0);
  const cv::Mat none = cv::Mat::zeros(s.hole.size(), CV_8UC1);
  EXPECT_EQ(cv::norm(FillHole(s.truth, none), s.truth, cv::NORM_INF), 0.0);
  // A hole over everything but a thin frame leaves no whole patch to copy:
  // the smooth fill, not a failure.
  cv::Mat most = cv::Mat::zeros(s.hole.size(), CV_8UC1);
  most(cv::Rect(3, 3, most.cols - 6, most.rows - 6)).setTo(255);
  const cv::Mat filled = FillHole(s.truth, most);
  EXPECT_EQ(filled.size(), s.truth.size());
}

}  // namespace
}  // namespace cmotion
