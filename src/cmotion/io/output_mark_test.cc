// cmotion's mark: on every picture and video it writes alone, on nothing
// else, and invisible to the pictures' readers.
#include "cmotion/io/output_mark.h"

#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

class OutputMarkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cmotion_output_mark_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

cv::Mat Picture() {
  cv::Mat p(24, 32, CV_8UC3);
  cv::randu(p, 0, 255);
  return p;
}

void WriteVideo(const fs::path& path) {
  VideoWriter writer(path, 10);
  for (int i = 0; i < 3; ++i) writer.Write(Picture());
  writer.Finish();
}

TEST_F(OutputMarkTest, APictureWrittenAloneCarriesTheMarkAndReadsTheSame) {
  const cv::Mat picture = Picture();
  WriteMarkedPng(dir_ / "marked.png", picture);
  WritePng(dir_ / "plain.png", picture);
  EXPECT_TRUE(CarriesMark(dir_ / "marked.png"));
  EXPECT_FALSE(CarriesMark(dir_ / "plain.png"));
  EXPECT_EQ(cv::norm(ReadImage(dir_ / "marked.png"), picture, cv::NORM_INF), 0);
  EXPECT_GT(fs::file_size(dir_ / "marked.png"), fs::file_size(dir_ / "plain.png"));
}

TEST_F(OutputMarkTest, EveryVideoKindCarriesTheMark) {
  for (const char* name : {"a.gif", "a.mp4", "a.avi"}) {
    WriteVideo(dir_ / name);
    EXPECT_TRUE(CarriesMark(dir_ / name)) << name;
    EXPECT_EQ(ReadVideo(dir_ / name).size(), 3u) << name;
  }
}

TEST_F(OutputMarkTest, AnotherProgramsVideoOrAnyOtherFileDoesNot) {
  cv::VideoWriter other((dir_ / "other.avi").string(), cv::CAP_FFMPEG,
                        cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(32, 24), true);
  ASSERT_TRUE(other.isOpened());
  for (int i = 0; i < 3; ++i) other.write(Picture());
  other.release();
  EXPECT_FALSE(CarriesMark(dir_ / "other.avi"));
  std::ofstream(dir_ / "notes.png") << "cmotion";
  EXPECT_FALSE(CarriesMark(dir_ / "notes.png"));
  EXPECT_FALSE(CarriesMark(dir_ / "absent.png"));
  // A copy of the mark alone is no PNG.
  std::ofstream(dir_ / "text.txt") << "tEXtSoftware cmotion";
  EXPECT_FALSE(CarriesMark(dir_ / "text.txt"));
}

}  // namespace
}  // namespace cmotion
