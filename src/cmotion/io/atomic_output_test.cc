// The rules for an existing output: a folder is replaced only when cmotion
// can show it wrote it (its marker lists everything in it), or with force;
// a single file only when it carries cmotion's mark, or with force; never an
// input under any name, nor a folder holding an input or the current folder.
#include "cmotion/io/atomic_output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "cmotion/core/error.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

class AtomicOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cmotion_atomic_output_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::current_path(saved_cwd_, ec);
    fs::remove_all(dir_);
  }
  fs::path dir_;
  fs::path saved_cwd_ = fs::current_path();
};

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Every file below `dir` with its bytes.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::ostringstream bytes;
    if (e.is_regular_file()) bytes << std::ifstream(e.path(), std::ios::binary).rdbuf();
    files[e.path().lexically_relative(dir).generic_string()] = bytes.str();
  }
  return files;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A folder this process wrote as an output: one frame, its marker.
void WriteOutputFolder(const fs::path& target, bool force = false) {
  OutputFolder out(target, {}, force);
  WritePng(out / "frame_0000.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(9)));
  fs::create_directories(out / "track_000");
  WritePng(out / "track_000" / "mask_0000.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(255)));
  out.Commit();
}

TEST_F(AtomicOutputTest, AFolderWithAForeignFileOfEveryKindCmotionWritesIsRefusedUntouched) {
  for (const std::string ext : {"png", "txt", "json", "gif", "mp4", "avi"}) {
    const fs::path target = dir_ / ("mine_" + ext);
    fs::create_directories(target);
    // A user's own file, named as cmotion names its outputs.
    WriteText(target / ("frame_0000." + ext), "the user's own " + ext);
    WriteText(target / "notes.txt", "do not lose me");
    const auto before = Snapshot(target);
    const std::string error = ErrorOf([&] { WriteOutputFolder(target); });
    EXPECT_NE(error.find(target.string() + ": holds 'frame_0000." + ext +
                         "', which cmotion did not write"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("--force"), std::string::npos) << error;
    EXPECT_EQ(Snapshot(target), before) << ext;
    EXPECT_THROW(CheckOutputFolder(target, {}), InputError);
  }
  // Nothing of the refused runs is left beside the folders.
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST_F(AtomicOutputTest, AFolderCmotionWroteIsReplacedWhole) {
  const fs::path target = dir_ / "out";
  WriteOutputFolder(target);
  EXPECT_TRUE(fs::exists(target / kOutputMarker));
  WriteText(target / "frame_0001.png", "left from another run?");
  // The marker does not list the added file: no longer provably ours.
  EXPECT_THROW(WriteOutputFolder(target), InputError);
  fs::remove(target / "frame_0001.png");
  EXPECT_NO_THROW(WriteOutputFolder(target));
  {
    OutputFolder again(target);
    WritePng(again / "mask_0000.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(0)));
    again.Commit();
  }
  EXPECT_FALSE(fs::exists(target / "frame_0000.png"));
  EXPECT_TRUE(fs::exists(target / "mask_0000.png"));
  // A marker that is not cmotion's proves nothing.
  WriteText(target / kOutputMarker, "something else\nmask_0000.png\n");
  EXPECT_THROW(CheckOutputFolder(target, {}), InputError);
}

TEST_F(AtomicOutputTest, ForceReplacesAForeignFolderButNeverOneHoldingAnInput) {
  const fs::path target = dir_ / "archive";
  fs::create_directories(target / "sub");
  WriteText(target / "holiday.png", "photo");
  WriteText(target / "sub" / "notes.txt", "notes");
  EXPECT_NO_THROW(WriteOutputFolder(target, /*force=*/true));
  EXPECT_FALSE(fs::exists(target / "holiday.png"));
  EXPECT_TRUE(fs::exists(target / "frame_0000.png"));

  WriteText(target / "photo.png", "the input");
  EXPECT_THROW(CheckOutputFolder(target, {target / "photo.png"}, /*force=*/true), InputError);
  EXPECT_THROW(CheckOutputFolder(target, {target}, /*force=*/true), InputError);
  EXPECT_TRUE(fs::exists(target / "photo.png"));
}

TEST_F(AtomicOutputTest, AnEmptyFolderIsUsed) {
  const fs::path target = dir_ / "empty";
  fs::create_directories(target);
  EXPECT_NO_THROW(WriteOutputFolder(target));
  EXPECT_TRUE(fs::exists(target / "frame_0000.png"));
}

TEST_F(AtomicOutputTest, AFileIsNeverReplacedByAFolderNorAFolderByAFile) {
  WriteText(dir_ / "out", "a file");
  EXPECT_THROW(CheckOutputFolder(dir_ / "out", {}, /*force=*/true), InputError);
  fs::create_directories(dir_ / "video.mp4");
  EXPECT_THROW(CheckOutputFile(dir_ / "video.mp4", {}), InputError);
  EXPECT_THROW(OutputFile(dir_ / "video.mp4"), InputError);
  EXPECT_TRUE(fs::is_directory(dir_ / "video.mp4"));
}

TEST_F(AtomicOutputTest, ASingleFileIsReplacedOnlyWhenCmotionWroteItOrWithForce) {
  const cv::Mat picture(3, 3, CV_8UC3, cv::Scalar(1, 2, 3));
  WriteMarkedPng(dir_ / "marked.png", picture);
  EXPECT_NO_THROW(CheckOutputFile(dir_ / "marked.png", {}));
  // A user's own picture of the same kind, and a file of another kind.
  WritePng(dir_ / "photo.png", picture);
  const std::string error = ErrorOf([&] { CheckOutputFile(dir_ / "photo.png", {}); });
  EXPECT_NE(error.find("cmotion did not write it"), std::string::npos) << error;
  EXPECT_NE(error.find("--force"), std::string::npos) << error;
  EXPECT_NO_THROW(CheckOutputFile(dir_ / "photo.png", {}, /*force=*/true));
  WriteText(dir_ / "clip.gif", "GIF89a....");
  EXPECT_THROW(CheckOutputFile(dir_ / "clip.gif", {}), InputError);
  WriteText(dir_ / "clip.avi", std::string("RIFF\0\0\0\0AVI LIST", 16));
  EXPECT_THROW(CheckOutputFile(dir_ / "clip.avi", {}), InputError);
  EXPECT_THROW(OutputFile(dir_ / "clip.avi"), InputError);
  EXPECT_NO_THROW(OutputFile(dir_ / "clip.avi", {}, /*force=*/true));
  WriteText(dir_ / "nothing.mp4", "");
  EXPECT_NO_THROW(CheckOutputFile(dir_ / "nothing.mp4", {}));
}

TEST_F(AtomicOutputTest, AnInputIsRefusedEvenWithForceUnderAnyName) {
  WriteMarkedPng(dir_ / "photo.png", cv::Mat(3, 3, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_THROW(CheckOutputFile(dir_ / "photo.png", {dir_ / "photo.png"}, true), InputError);
  fs::create_hard_link(dir_ / "photo.png", dir_ / "same.png");
  fs::create_symlink(dir_ / "photo.png", dir_ / "link.png");
  const std::string error =
      ErrorOf([&] { CheckOutputFile(dir_ / "same.png", {dir_ / "photo.png"}, true); });
  EXPECT_NE(error.find("input"), std::string::npos) << error;
  EXPECT_THROW(CheckOutputFile(dir_ / "link.png", {dir_ / "photo.png"}, true), InputError);
  EXPECT_THROW(CheckOutputFile(dir_ / "photo.png", {dir_ / "link.png"}, true), InputError);
}

TEST_F(AtomicOutputTest, TheCurrentFolderOrOneAboveItIsRefused) {
  fs::create_directories(dir_ / "work" / "deeper");
  fs::current_path(dir_ / "work" / "deeper");
  std::string error = ErrorOf([] { CheckOutputFolder(".", {}, /*force=*/true); });
  EXPECT_NE(error.find("contains the current folder"), std::string::npos) << error;
  EXPECT_THROW(CheckOutputFolder("..", {}, /*force=*/true), InputError);
  EXPECT_THROW(CheckOutputFolder(dir_ / "work", {}, /*force=*/true), InputError);
  EXPECT_THROW(CheckOutputFile(".", {}), InputError);
  EXPECT_NO_THROW(CheckOutputFolder("out", {}));
}

TEST_F(AtomicOutputTest, AGifGetsTheModeAPngGets) {
  const cv::Mat frame(8, 8, CV_8UC3, cv::Scalar(40, 80, 120));
  WritePng(dir_ / "a.png", frame);
  {
    VideoWriter gif(dir_ / "a.gif", 10);
    gif.Write(frame);
    gif.Finish();
  }
  struct stat png_stat {
  }, gif_stat{};
  ASSERT_EQ(stat((dir_ / "a.png").c_str(), &png_stat), 0);
  ASSERT_EQ(stat((dir_ / "a.gif").c_str(), &gif_stat), 0);
  EXPECT_EQ(gif_stat.st_mode & 0777, png_stat.st_mode & 0777);
  // With the usual umask 022 both are readable by everyone.
  const mode_t mask = umask(0);
  umask(mask);
  EXPECT_EQ(png_stat.st_mode & 0777, 0666u & ~mask);
}

}  // namespace
}  // namespace cmotion
