#include "cmotion/io/frame_folder.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cmotion_ff_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(NaturalLess, ComparesDigitRunsByValue) {
  EXPECT_TRUE(NaturalLess("img2.png", "img10.png"));
  EXPECT_FALSE(NaturalLess("img10.png", "img2.png"));
  EXPECT_TRUE(NaturalLess("a.png", "b.png"));
  EXPECT_TRUE(NaturalLess("x1", "x1a"));
  EXPECT_TRUE(NaturalLess("x01", "x1") != NaturalLess("x1", "x01"));
  EXPECT_FALSE(NaturalLess("same", "same"));
}

TEST(FrameFolder, NumberedNamesGiveIndicesWithGaps) {
  const fs::path dir = FreshDir("numbered");
  const cv::Mat m(3, 3, CV_8UC1, cv::Scalar(255));
  for (int i : {0, 1, 4}) cv::imwrite((dir / FrameName(i)).string(), m);
  for (int i : {1, 4, 7}) cv::imwrite((dir / MaskName(i)).string(), m);
  cv::imwrite((dir / "notes.png").string(), m);  // ignored beside numbered names
  const auto frames = ListFrameFolder(dir);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].index, 0);
  EXPECT_TRUE(frames[0].mask.empty());
  EXPECT_EQ(frames[2].index, 4);
  EXPECT_FALSE(frames[2].image.empty());
  EXPECT_FALSE(frames[2].mask.empty());
  EXPECT_EQ(frames[3].index, 7);
  EXPECT_TRUE(frames[3].image.empty());
  fs::remove_all(dir);
}

TEST(FrameFolder, OtherNamesInNaturalOrder) {
  const fs::path dir = FreshDir("natural");
  const cv::Mat m(3, 3, CV_8UC1, cv::Scalar(255));
  for (const char* name : {"p10.png", "p2.png", "p1.jpg"}) cv::imwrite((dir / name).string(), m);
  const auto frames = ListFrameFolder(dir);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].image.filename(), "p1.jpg");
  EXPECT_EQ(frames[1].image.filename(), "p2.png");
  EXPECT_EQ(frames[2].image.filename(), "p10.png");
  EXPECT_EQ(frames[2].index, 2);
  fs::remove_all(dir);
}

TEST(FrameFolder, EmptyMissingAndFileAreErrors) {
  const fs::path dir = FreshDir("empty");
  EXPECT_THROW(ListFrameFolder(dir), InputError);
  EXPECT_THROW(ListFrameFolder(dir / "missing"), InputError);
  cv::imwrite((dir / "a.png").string(), cv::Mat(2, 2, CV_8UC1));
  EXPECT_THROW(ListFrameFolder(dir / "a.png"), InputError);
  fs::remove_all(dir);
}

TEST(FrameFolder, MasksOfDifferentSizesAreRefused) {
  const fs::path dir = FreshDir("sizes");
  cv::imwrite((dir / MaskName(0)).string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
  cv::imwrite((dir / MaskName(1)).string(), cv::Mat(4, 5, CV_8UC1, cv::Scalar(255)));
  try {
    ReadMaskFolder(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.subject(), (dir / MaskName(1)).string());
  }
  fs::remove_all(dir);
}

TEST(FrameFolder, CroppedMasksAreTheMasksWholeAgainInTheirBoxes) {
  const fs::path dir = FreshDir("cropped");
  std::vector<cv::Mat> written;
  for (int i = 0; i < 4; ++i) {
    cv::Mat m = cv::Mat::zeros(120, 90, CV_8UC1);
    if (i != 2) {  // frame 2 is empty
      cv::ellipse(m, {20 + 15 * i, 60}, {8, 30}, 10.0 * i, 0, 360, cv::Scalar(255), cv::FILLED);
      m.at<uchar>(5, 80 - i) = 255;  // a stray pixel far from the rest
    }
    cv::imwrite((dir / MaskName(i)).string(), m);
    written.push_back(m);
  }
  CroppedMasks cropped;
  const MaskSequence seq = ReadMaskFolder(dir, ColourFrames::kNone, 2, &cropped);
  EXPECT_TRUE(seq.masks.empty());
  EXPECT_EQ(seq.indices, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(cropped.size(), 4);
  EXPECT_EQ(cropped.frame_size(), cv::Size(90, 120));
  std::size_t whole = 0;
  for (int i = 0; i < 4; ++i) {
    const cv::Mat full = cropped.Full(i);
    ASSERT_EQ(full.size(), written[i].size());
    EXPECT_EQ(cv::norm(full, written[i], cv::NORM_INF), 0) << i;
    EXPECT_EQ(cropped.box(i), cv::boundingRect(written[i])) << i;
    whole += written[i].total();
  }
  EXPECT_TRUE(cropped.box(2).empty());
  EXPECT_LT(cropped.bytes(), whole / 2);
  // A mask of another size is refused as when the masks are held whole.
  cv::imwrite((dir / MaskName(4)).string(), cv::Mat::zeros(10, 10, CV_8UC1));
  EXPECT_THROW(ReadMaskFolder(dir, ColourFrames::kNone, 2, &cropped), InputError);
  fs::remove_all(dir);
}

TEST(FrameFolder, MaskFromAlphaWhenNoMaskFile) {
  const fs::path dir = FreshDir("alpha");
  cv::Mat rgba(4, 4, CV_8UC4, cv::Scalar(50, 60, 70, 0));
  rgba.at<cv::Vec4b>(2, 3)[3] = 255;
  cv::imwrite((dir / FrameName(3)).string(), rgba);
  const MaskSequence seq = ReadMaskFolder(dir);
  ASSERT_EQ(seq.masks.size(), 1u);
  EXPECT_EQ(seq.indices[0], 3);
  EXPECT_EQ(cv::countNonZero(seq.masks[0]), 1);
  EXPECT_EQ(seq.masks[0].at<uchar>(2, 3), 255);
  fs::remove_all(dir);
}

TEST(FrameFolder, FrameImagesBesideTheMasks) {
  const fs::path dir = FreshDir("colours");
  for (int t = 0; t < 2; ++t) {
    cv::imwrite((dir / MaskName(t)).string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
    cv::imwrite((dir / FrameName(t)).string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(10 * t, 20, 30)));
  }
  const std::vector<cv::Mat> images = ReadMaskFolder(dir, true).images;
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[1].type(), CV_8UC3);
  EXPECT_EQ(images[1].at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  // Named to be read later: the same images, read from their files; one of
  // another size than its mask is an input error naming it.
  const MaskSequence later = ReadMaskFolder(dir, ColourFrames::kLater, 2);
  EXPECT_TRUE(later.images.empty());
  ASSERT_EQ(later.image_files.size(), 2u);
  EXPECT_EQ(later.masks.size(), 2u);
  EXPECT_EQ(
      cv::norm(ReadImageOfSize(later.image_files[1], cv::Size(4, 4)), images[1], cv::NORM_INF), 0);
  try {
    ReadImageOfSize(later.image_files[0], cv::Size(5, 4));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(FrameName(0)), std::string::npos) << e.what();
  }
  // A frame with a mask and no image: no colours for the sequence.
  cv::imwrite((dir / MaskName(2)).string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
  EXPECT_TRUE(ReadMaskFolder(dir, true).images.empty());
  fs::remove_all(dir);
  // Masks alone: none.
  const fs::path masks = FreshDir("masks_only");
  cv::imwrite((masks / MaskName(0)).string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
  EXPECT_TRUE(ReadMaskFolder(masks, true).images.empty());
  fs::remove_all(masks);
  // Frames with alpha and no masks: the images are the colours, their alpha
  // the masks.
  const fs::path rgba = FreshDir("rgba_only");
  cv::Mat frame(4, 4, CV_8UC4, cv::Scalar(10, 20, 30, 0));
  frame.at<cv::Vec4b>(1, 2) = {40, 50, 60, 255};
  cv::imwrite((rgba / FrameName(0)).string(), frame);
  const MaskSequence seq = ReadMaskFolder(rgba, true);
  ASSERT_EQ(seq.images.size(), 1u);
  EXPECT_EQ(seq.images[0].type(), CV_8UC4);
  EXPECT_EQ(seq.images[0].at<cv::Vec4b>(1, 2), cv::Vec4b(40, 50, 60, 255));
  EXPECT_EQ(cv::countNonZero(seq.masks[0]), 1);
  // An image of another size than its mask is an input error.
  cv::imwrite((rgba / MaskName(1)).string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
  cv::imwrite((rgba / FrameName(1)).string(), cv::Mat(5, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_THROW(ReadMaskFolder(rgba, true), InputError);
  EXPECT_NO_THROW(ReadMaskFolder(rgba));  // the masks alone agree
  fs::remove_all(rgba);
}

}  // namespace
}  // namespace cmotion
