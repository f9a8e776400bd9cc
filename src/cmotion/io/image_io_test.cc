#include "cmotion/io/image_io.h"

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/io/atomic_output.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("cmotion_image_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

int CountEntries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST_F(ImageIoTest, ReadsGreyRgbRgbaAnd16Bit) {
  cv::Mat grey(4, 5, CV_8UC1, cv::Scalar(200));
  cv::Mat rgba(4, 5, CV_8UC4, cv::Scalar(10, 20, 30, 255));
  cv::Mat deep(4, 5, CV_16UC3, cv::Scalar(65535, 0, 257 * 100));
  cv::imwrite((dir_ / "g.png").string(), grey);
  cv::imwrite((dir_ / "a.png").string(), rgba);
  cv::imwrite((dir_ / "d.png").string(), deep);
  cv::imwrite((dir_ / "j.jpg").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(0, 128, 255)));

  const cv::Mat g = ReadImage(dir_ / "g.png");
  EXPECT_EQ(g.type(), CV_8UC3);
  EXPECT_EQ(g.at<cv::Vec3b>(1, 1), cv::Vec3b(200, 200, 200));
  const cv::Mat a = ReadImage(dir_ / "a.png");
  EXPECT_EQ(a.type(), CV_8UC4);
  const cv::Mat d = ReadImage(dir_ / "d.png");
  EXPECT_EQ(d.type(), CV_8UC3);
  EXPECT_EQ(d.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 100));
  const cv::Mat j = ReadImage(dir_ / "j.jpg");
  EXPECT_EQ(j.size(), cv::Size(8, 8));
  EXPECT_NEAR(j.at<cv::Vec3b>(4, 4)[2], 255, 3);
}

TEST_F(ImageIoTest, MaskIsThresholdOrAlpha) {
  cv::Mat grey(2, 3, CV_8UC1);
  grey.at<uchar>(0, 0) = 127;
  grey.at<uchar>(0, 1) = 128;
  grey.at<uchar>(0, 2) = 255;
  grey.row(1).setTo(0);
  cv::imwrite((dir_ / "m.png").string(), grey);
  const cv::Mat m = ReadMask(dir_ / "m.png");
  EXPECT_EQ(m.type(), CV_8UC1);
  EXPECT_EQ(m.at<uchar>(0, 0), 0);
  EXPECT_EQ(m.at<uchar>(0, 1), 255);
  EXPECT_EQ(m.at<uchar>(0, 2), 255);
  EXPECT_EQ(cv::countNonZero(m.row(1)), 0);

  cv::Mat rgba(2, 2, CV_8UC4, cv::Scalar(255, 255, 255, 0));  // white but transparent
  rgba.at<cv::Vec4b>(1, 1) = {0, 0, 0, 200};                  // black but opaque
  cv::imwrite((dir_ / "a.png").string(), rgba);
  const cv::Mat ma = ReadMask(dir_ / "a.png");
  EXPECT_EQ(ma.at<uchar>(0, 0), 0);
  EXPECT_EQ(ma.at<uchar>(1, 1), 255);
}

TEST_F(ImageIoTest, BadFilesAreInputErrorsNamingTheFile) {
  const fs::path corrupt = dir_ / "corrupt.png";
  {
    std::ofstream out(corrupt, std::ios::binary);
    out << "\x89PNG\r\n\x1a\n this is not really a png";
  }
  const fs::path empty = dir_ / "empty.png";
  std::ofstream(empty).close();
  for (const fs::path& p : {dir_ / "missing.png", corrupt, empty, dir_}) {
    try {
      ReadImage(p);
      FAIL() << "no error for " << p;
    } catch (const InputError& e) {
      EXPECT_EQ(e.subject(), p.string());
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
    EXPECT_THROW(ReadMask(p), InputError);
  }
}

TEST_F(ImageIoTest, MaskOfAnotherSizeIsRefused) {
  EXPECT_NO_THROW(CheckSameSize(cv::Mat(3, 4, CV_8UC1), cv::Size(4, 3), "m.png"));
  try {
    CheckSameSize(cv::Mat(3, 4, CV_8UC1), cv::Size(5, 3), "m.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.png: is 4x3 but its image is 5x3");
  }
}

TEST_F(ImageIoTest, WritePngIsAtomicAndRefusesAMissingFolder) {
  const cv::Mat image(6, 7, CV_8UC3, cv::Scalar(1, 2, 3));
  WritePng(dir_ / "out.png", image);
  EXPECT_EQ(CountEntries(dir_), 1);  // no temporary left behind
  const cv::Mat back = ReadImage(dir_ / "out.png");
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0);
  EXPECT_THROW(WritePng(dir_ / "no" / "such" / "out.png", image), InputError);
  EXPECT_EQ(CountEntries(dir_), 1);
}

TEST_F(ImageIoTest, OutputFolderAppearsOnlyOnCommit) {
  const fs::path target = dir_ / "out";
  {
    OutputFolder folder(target);
    WritePng(folder / "frame_0000.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(9)));
    EXPECT_FALSE(fs::exists(target));
  }  // destroyed without Commit: nothing remains
  EXPECT_EQ(CountEntries(dir_), 0);
  {
    OutputFolder folder(target);
    WritePng(folder / "frame_0000.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(9)));
    folder.Commit();
  }
  EXPECT_TRUE(fs::exists(target / "frame_0000.png"));
  EXPECT_EQ(CountEntries(dir_), 1);
  // A cmotion output may be replaced; a folder with foreign files may not.
  {
    OutputFolder again(target);
    again.Commit();
  }
  EXPECT_FALSE(fs::exists(target / "frame_0000.png"));
  std::ofstream(target / "thesis.docx").close();
  EXPECT_THROW(OutputFolder refused(target), InputError);
  EXPECT_TRUE(fs::exists(target / "thesis.docx"));
}

TEST_F(ImageIoTest, OutputFolderWithATrailingSeparator) {
  OutputFolder folder(dir_.string() + "/out/");
  WritePng(folder / "frame_0000.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(9)));
  folder.Commit();
  EXPECT_TRUE(fs::exists(dir_ / "out" / "frame_0000.png"));
  EXPECT_EQ(CountEntries(dir_), 1);
}

TEST_F(ImageIoTest, OutputMayNotOverwriteOrContainAnInput) {
  fs::create_directories(dir_ / "in");
  EXPECT_THROW(CheckOutputTarget(dir_ / "in", {dir_ / "in"}), InputError);
  EXPECT_THROW(CheckOutputTarget(dir_, {dir_ / "in" / "a.png"}), InputError);
  EXPECT_THROW(CheckOutputTarget(dir_ / "in" / "out", {dir_ / "in"}), InputError);
  EXPECT_NO_THROW(CheckOutputTarget(dir_ / "out", {dir_ / "in"}));
}

// The error CheckLooksLikeMask throws for `image`, or "" when it passes.
std::string MaskProblem(const cv::Mat& image) {
  try {
    CheckLooksLikeMask(image, "m.png");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(ImageIoTest, APhotoOrAColourFrameIsNoMask) {
  // A mask: a figure on black, soft at its edge, saved grey or in colour.
  cv::Mat mask(100, 80, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(20, 10, 40, 80), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(19, 9, 42, 82), cv::Scalar(128), 1);
  EXPECT_EQ(MaskProblem(mask), "");
  cv::Mat bgr;
  cv::cvtColor(mask, bgr, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(MaskProblem(bgr), "");
  // A grey photo: every level.
  cv::Mat photo(100, 80, CV_8UC1);
  cv::randu(photo, 0, 256);
  EXPECT_NE(MaskProblem(photo).find("black or white"), std::string::npos) << MaskProblem(photo);
  // A colour frame: a red figure on a plain white ground (two levels of grey
  // at most, but in colour).
  cv::Mat frame(100, 80, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(frame, cv::Rect(20, 10, 40, 80), cv::Scalar(30, 30, 220), cv::FILLED);
  EXPECT_NE(MaskProblem(frame).find("colour picture"), std::string::npos) << MaskProblem(frame);
  // Inverted: the person black on white, 91% of it "on".
  cv::Mat inverted(100, 100, CV_8UC1, cv::Scalar(255));
  cv::rectangle(inverted, cv::Rect(40, 30, 18, 50), cv::Scalar(0), cv::FILLED);
  const std::string error = MaskProblem(inverted);
  EXPECT_NE(error.find("91% of it is foreground"), std::string::npos) << error;
  EXPECT_NE(error.find("a mask is white"), std::string::npos) << error;
  // Read from a file: the file is named.
  cv::imwrite((dir_ / "photo.png").string(), photo);
  EXPECT_THROW(ReadPersonMask(dir_ / "photo.png"), InputError);
  EXPECT_NO_THROW(ReadMask(dir_ / "photo.png"));
}

}  // namespace
}  // namespace cmotion
