#include "cmotion/io/video_io.h"

#include <gif_lib.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cmotion_video_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Frame t: a grey background with a red square whose x position moves.
cv::Mat TestFrame(int t, bool alpha) {
  cv::Mat frame(48, 64, alpha ? CV_8UC4 : CV_8UC3, cv::Scalar(128, 128, 128, 0));
  frame(cv::Rect(4 + 4 * t, 10, 16, 16)).setTo(cv::Scalar(0, 0, 255, 255));
  return frame;
}

class VideoRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(VideoRoundTrip, WritesThenReadsBackFrames) {
  const fs::path dir = FreshDir("rt" + GetParam().substr(1));
  const fs::path path = dir / ("clip" + GetParam());
  {
    VideoWriter writer(path, 10);
    for (int t = 0; t < 6; ++t) writer.Write(TestFrame(t, false));
    EXPECT_FALSE(fs::exists(path));  // only the temporary exists before Finish
    writer.Finish();
  }
  ASSERT_TRUE(fs::exists(path));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  const std::vector<cv::Mat> frames = ReadVideo(path);
  ASSERT_EQ(frames.size(), 6u);
  // Lossy codecs: the square's centre is still red, the background grey.
  const cv::Vec3b centre = frames[3].at<cv::Vec3b>(18, 4 + 12 + 8);
  EXPECT_GT(centre[2], 180);
  EXPECT_LT(centre[1], 80);
  const cv::Vec3b bg = frames[3].at<cv::Vec3b>(40, 60);
  EXPECT_NEAR(bg[1], 128, 20);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Containers, VideoRoundTrip, ::testing::Values(".mp4", ".avi"));

// .mp4 is H.264 through FFmpeg's libx264 (io/h264_writer.h): a textured
// clip read back close to what was written (within 2.5 dB of the PSNR that
// its colours' 4:2:0 subsampling alone leaves, a round trip through I420),
// at the frame rate given; an odd size is padded to an even one by its last
// column and row.
TEST(H264Writer, AClipReadsBackCloseToWhatWasWritten) {
  const fs::path dir = FreshDir("h264");
  cv::RNG rng(7);
  cv::Mat texture(77, 101, CV_8UC3);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 2.0);
  std::vector<cv::Mat> written;
  for (int t = 0; t < 12; ++t) {
    cv::Mat frame = texture.clone();
    cv::circle(frame, cv::Point(20 + 5 * t, 38), 9, cv::Scalar(30, 200, 60), cv::FILLED);
    written.push_back(frame);
  }
  const fs::path path = dir / "clip.mp4";
  {
    VideoWriter writer(path, 12.5);
    for (const cv::Mat& f : written) writer.Write(f);
    writer.Finish();
  }
  double fps = 0;
  const std::vector<cv::Mat> frames = ReadVideo(path, -1, &fps);
  ASSERT_EQ(frames.size(), written.size());
  EXPECT_NEAR(fps, 12.5, 0.01);
  EXPECT_EQ(frames[0].size(), cv::Size(102, 78));
  for (std::size_t t = 0; t < frames.size(); ++t) {
    const cv::Mat inside = frames[t](cv::Rect(0, 0, 101, 77));
    cv::Mat even, yuv, back;
    cv::copyMakeBorder(written[t], even, 0, 1, 0, 1, cv::BORDER_REPLICATE);
    cv::cvtColor(even, yuv, cv::COLOR_BGR2YUV_I420);
    cv::cvtColor(yuv, back, cv::COLOR_YUV2BGR_I420);
    const double floor = cv::PSNR(back(cv::Rect(0, 0, 101, 77)), written[t]);
    EXPECT_GT(cv::PSNR(inside, written[t]), floor - 2.5) << t << ": 4:2:0 alone " << floor;
    // The padding repeats the last column.
    EXPECT_LT(cv::norm(frames[t].col(101), frames[t].col(100), cv::NORM_L1) / 78, 12) << t;
  }
  fs::remove_all(dir);
}

TEST(Gif, AnimatedGifWithTransparencyDecodes) {
  const fs::path dir = FreshDir("gif");
  const fs::path path = dir / "clip.gif";
  {
    VideoWriter writer(path, 10);
    for (int t = 0; t < 4; ++t) writer.Write(TestFrame(t, true));
    writer.Finish();
  }
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr) << GifErrorString(error);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->SWidth, 64);
  EXPECT_EQ(gif->SHeight, 48);
  ASSERT_EQ(gif->ImageCount, 4);
  // Frame 2: the square's pixel is red, a background pixel is transparent.
  const SavedImage& image = gif->SavedImages[2];
  GraphicsControlBlock gcb;
  ASSERT_EQ(DGifSavedExtensionToGCB(gif, 2, &gcb), GIF_OK);
  EXPECT_EQ(gcb.TransparentColor, 255);
  EXPECT_EQ(gcb.DelayTime, 10);
  const int inside = image.RasterBits[18 * 64 + 4 + 8 + 8];
  const GifColorType c = image.ImageDesc.ColorMap->Colors[inside];
  EXPECT_GT(c.Red, 200);
  EXPECT_LT(c.Green, 60);
  EXPECT_EQ(image.RasterBits[40 * 64 + 60], 255);
  DGifCloseFile(gif, &error);
  fs::remove_all(dir);
}

TEST(Video, BadPathsAreInputErrors) {
  const fs::path dir = FreshDir("bad");
  EXPECT_THROW(VideoReader(dir / "missing.mp4"), InputError);
  {
    std::ofstream out(dir / "junk.mp4");
    out << "not a video at all";
  }
  EXPECT_THROW(ReadVideo(dir / "junk.mp4"), InputError);
  EXPECT_THROW(VideoWriter(dir / "clip.webm", 10), InputError);
  EXPECT_THROW(VideoWriter(dir / "no" / "clip.mp4", 10), InputError);
  {
    VideoWriter empty(dir / "empty.mp4", 10);
    EXPECT_THROW(empty.Finish(), InputError);
  }
  EXPECT_FALSE(fs::exists(dir / "empty.mp4"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cmotion
