// The temporaries' names and the removal of those that dead runs left.
#include "cmotion/io/temporaries.h"

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "cmotion/io/atomic_output.h"

namespace cmotion {
namespace {
namespace fs = std::filesystem;

TEST(TemporariesTest, ThePidIsReadFromATemporarysNameOnly) {
  EXPECT_EQ(TemporaryPid(".out.tmp-1234-0"), 1234);
  EXPECT_EQ(TemporaryPid(".clip.tmp-77-12.mp4"), 77);
  EXPECT_EQ(TemporaryPid(".out.tmp-5-3.old"), 5);
  EXPECT_EQ(TemporaryPid(TemporarySibling("/x/out.gif", ".gif").filename().string()), getpid());
  for (const char* other : {"out.tmp-12-0", ".out.tmp-12", ".out.tmp--1-0", ".out.tmp-x-0",
                            ".out.tmp-12-", "frame_0000.png", ".tmp-3-4x"}) {
    EXPECT_EQ(TemporaryPid(other), -1) << other;
  }
}

// A PID that was a process's and is no longer (a child that has exited).
long DeadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

TEST(TemporariesTest, ADeadRunsTemporariesGoTheLivingStay) {
  const fs::path dir =
      fs::temp_directory_path() / ("cmotion_temporaries_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string dead = std::to_string(DeadPid());
  const std::string alive = std::to_string(getppid());
  fs::create_directories(dir / (".out.tmp-" + dead + "-0") / "deeper");
  std::ofstream(dir / (".clip.tmp-" + dead + "-3.mp4")) << "half a video";
  fs::create_directories(dir / (".out.tmp-" + alive + "-0"));
  std::ofstream(dir / "mine.tmp-1-0") << "a user's file";
  RemoveStaleTemporaries(dir);
  EXPECT_FALSE(fs::exists(dir / (".out.tmp-" + dead + "-0")));
  EXPECT_FALSE(fs::exists(dir / (".clip.tmp-" + dead + "-3.mp4")));
  EXPECT_TRUE(fs::exists(dir / (".out.tmp-" + alive + "-0")));
  EXPECT_TRUE(fs::exists(dir / "mine.tmp-1-0"));
  // Checking an output beside them removes them too.
  fs::create_directories(dir / (".out.tmp-" + dead + "-1"));
  CheckOutputFolder(dir / "out", {});
  EXPECT_FALSE(fs::exists(dir / (".out.tmp-" + dead + "-1")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cmotion
