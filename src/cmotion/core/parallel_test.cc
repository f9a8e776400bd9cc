#include "cmotion/core/parallel.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

// Every item made once, used in order, and never more than the window
// ahead of the last used: the slot i % window is not overwritten before
// it is used.
TEST(OrderedParallelFor, UsesEveryItemInOrderWithinTheWindow) {
  for (int threads : {1, 2, 4}) {
    for (int window : {1, 3, 8}) {
      constexpr int kItems = 200;
      std::vector<int> slots(window, -1), used;
      std::atomic<int> made{0}, ahead{0};
      std::atomic<int> last_used{-1};
      OrderedParallelFor(
          kItems, window,
          [&](int i) {
            // (The window: i is at most window - 1 past the last used.)
            if (i - last_used.load() > window) ++ahead;
            if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
            slots[i % window] = i;
            ++made;
          },
          [&](int i) {
            EXPECT_EQ(slots[i % window], i) << "threads " << threads << " window " << window;
            used.push_back(i);
            last_used = i;
          },
          threads);
      EXPECT_EQ(made.load(), kItems);
      EXPECT_EQ(ahead.load(), 0);
      ASSERT_EQ(static_cast<int>(used.size()), kItems);
      for (int i = 0; i < kItems; ++i) EXPECT_EQ(used[i], i);
    }
  }
}

// Items 30 and 70 fail, 30 after a pause: every item below 30 is used, none
// from 30 on, and item 30's error is the one rethrown; an error in `use`
// stops the pipeline and is rethrown.
TEST(OrderedParallelFor, TheLowestFailingItemStopsItAndItsErrorIsRethrown) {
  for (int threads : {1, 2, 4}) {
    std::vector<int> used;
    try {
      OrderedParallelFor(
          100, 6,
          [](int i) {
            if (i == 30) std::this_thread::sleep_for(std::chrono::milliseconds(30));
            if (i == 30 || i == 70) throw std::runtime_error("item " + std::to_string(i));
          },
          [&](int i) { used.push_back(i); }, threads);
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "item 30");
    }
    ASSERT_EQ(used.size(), 30u) << "threads " << threads;
    for (int i = 0; i < 30; ++i) EXPECT_EQ(used[i], i);
    int made = 0;
    EXPECT_THROW(OrderedParallelFor(
                     1000, 4, [&](int) { ++made; },
                     [](int i) {
                       if (i == 5) throw std::runtime_error("use");
                     },
                     threads),
                 std::runtime_error);
    EXPECT_LT(made, 1000);
  }
}

TEST(TaskQueue, RunsEveryTaskAndRethrowsTheFirstError) {
  std::atomic<int> sum{0};
  {
    TaskQueue queue(2, 3);
    for (int i = 1; i <= 100; ++i) queue.Submit([&sum, i] { sum += i; });
    queue.Finish();
  }
  EXPECT_EQ(sum.load(), 5050);
  TaskQueue failing(2, 2);
  EXPECT_THROW(
      {
        for (int i = 0; i < 1000; ++i) {
          failing.Submit([i] {
            if (i == 3) throw std::runtime_error("task 3");
          });
        }
        failing.Finish();
      },
      std::runtime_error);
}

}  // namespace
}  // namespace cmotion
