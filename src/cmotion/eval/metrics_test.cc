#include "cmotion/eval/metrics.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "cmotion/core/error.h"
#include "cmotion/io/frame_folder.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

cv::Mat Rect(int x, int y, int w, int h, cv::Size size = {100, 80}) {
  cv::Mat m(size, CV_8UC1, cv::Scalar(0));
  m(cv::Rect(x, y, w, h)).setTo(255);
  return m;
}

TEST(Metrics, IdenticalMasksScoreOne) {
  const cv::Mat m = Rect(10, 10, 30, 40);
  const MaskScores s = CompareMasks(m, m);
  EXPECT_DOUBLE_EQ(s.iou, 1);
  EXPECT_DOUBLE_EQ(s.dice, 1);
  EXPECT_DOUBLE_EQ(s.accuracy, 1);
  EXPECT_DOUBLE_EQ(s.boundary_f, 1);
}

// A w x h rectangle shifted by d pixels in x: |P ∩ T| = (w - d) h,
// |P ∪ T| = (w + d) h, the union's box is (w + d) x h.
TEST(Metrics, ShiftedRectangleGivesClosedFormScores) {
  const int w = 30, h = 40, d = 6;
  const MaskScores s = CompareMasks(Rect(10 + d, 10, w, h), Rect(10, 10, w, h), 0.0);
  EXPECT_DOUBLE_EQ(s.iou, double(w - d) / (w + d));
  EXPECT_DOUBLE_EQ(s.dice, double(w - d) / w);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0 - 2.0 * d * h / double((w + d) * h));
  // The shifted side edges miss each other at tolerance 0 and all boundary
  // pixels match once the tolerance reaches the shift.
  EXPECT_LT(s.boundary_f, 1.0);
  EXPECT_DOUBLE_EQ(CompareMasks(Rect(10 + d, 10, w, h), Rect(10, 10, w, h), d).boundary_f, 1.0);
}

TEST(Metrics, DisjointAndEmptyMasks) {
  const MaskScores s = CompareMasks(Rect(0, 0, 10, 10), Rect(50, 50, 10, 10));
  EXPECT_DOUBLE_EQ(s.iou, 0);
  EXPECT_DOUBLE_EQ(s.dice, 0);
  const cv::Mat empty(80, 100, CV_8UC1, cv::Scalar(0));
  EXPECT_DOUBLE_EQ(CompareMasks(empty, empty).iou, 1);
  EXPECT_DOUBLE_EQ(CompareMasks(empty, Rect(0, 0, 5, 5)).iou, 0);
}

TEST(Metrics, TextureErrorInsideTheOverlapOnly) {
  cv::Mat a(10, 10, CV_8UC3, cv::Scalar(100, 100, 100));
  cv::Mat b(10, 10, CV_8UC3, cv::Scalar(110, 90, 100));
  b(cv::Rect(0, 0, 5, 10)).setTo(cv::Scalar(0, 0, 0));  // outside the overlap
  const cv::Mat ma = Rect(5, 0, 5, 10, {10, 10}), mb = Rect(3, 0, 7, 10, {10, 10});
  const auto e = TextureError(a, b, ma, mb);
  ASSERT_TRUE(e.has_value());
  EXPECT_DOUBLE_EQ(*e, (10.0 + 10.0 + 0.0) / 3.0);
  EXPECT_FALSE(TextureError(a, b, Rect(0, 0, 2, 2, {10, 10}), Rect(5, 5, 2, 2, {10, 10})));
}

TEST(Metrics, OverlayColoursFollowFig14) {
  const cv::Mat o = OverlayPicture(Rect(10, 0, 20, 10), Rect(0, 0, 20, 10));
  EXPECT_EQ(o.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));       // truth only: black
  EXPECT_EQ(o.at<cv::Vec3b>(5, 25), cv::Vec3b(30, 30, 220));  // prediction only: red
  EXPECT_EQ(o.at<cv::Vec3b>(5, 15), cv::Vec3b(200, 60, 30));  // both: blue
  EXPECT_EQ(o.at<cv::Vec3b>(50, 50), cv::Vec3b(255, 255, 255));
}

TEST(Metrics, FoldersMatchByIndexAndMissingFramesAreErrors) {
  const fs::path root = fs::temp_directory_path() / "cmotion_eval_folders";
  fs::remove_all(root);
  fs::create_directories(root / "pred");
  fs::create_directories(root / "truth");
  for (int i : {0, 2}) {
    cv::imwrite((root / "truth" / MaskName(i)).string(), Rect(10, 10, 30, 40));
    cv::imwrite((root / "pred" / MaskName(i)).string(), Rect(10 + 2 * i, 10, 30, 40));
  }
  EvalOptions options;
  options.overlay_dir = root / "overlay";
  const FolderEvaluation r = EvaluateFolders(root / "pred", root / "truth", options);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(r.frames[0].scores.iou, 1.0);
  EXPECT_DOUBLE_EQ(r.frames[1].scores.iou, 26.0 / 34.0);
  EXPECT_DOUBLE_EQ(r.mean.iou, (1.0 + 26.0 / 34.0) / 2);
  EXPECT_EQ(r.worst_index, 2);
  EXPECT_TRUE(fs::exists(root / "overlay" / "overlay_0002.png"));
  cv::imwrite((root / "truth" / MaskName(5)).string(), Rect(10, 10, 30, 40));
  EXPECT_THROW(EvaluateFolders(root / "pred", root / "truth"), InputError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace cmotion
