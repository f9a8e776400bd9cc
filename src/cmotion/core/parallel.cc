#include "cmotion/core/parallel.h"

#include <algorithm>
#include <atomic>

#include "cmotion/core/check.h"

namespace cmotion {

int ThreadCount(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

void ParallelFor(int n, const std::function<void(int)>& f, int threads) {
  if (n <= 0) return;
  const int count = std::min(ThreadCount(threads), n);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  int error_index = n;
  std::mutex error_mutex;
  auto work = [&] {
    for (int i = next++; i < n && !failed; i = next++) {
      try {
        f(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        // Items are taken in order, so every index below i was taken before
        // it and runs to its end: the lowest failing index is the one a
        // loop in order would have stopped at.
        if (i < error_index) error = std::current_exception(), error_index = i;
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void OrderedParallelFor(int n, int window, const std::function<void(int)>& make,
                        const std::function<void(int)>& use, int threads) {
  if (n <= 0) return;
  CMOTION_CHECK_GE(window, 1);
  const int workers = std::min({ThreadCount(threads), n, window});
  if (workers == 1) {
    for (int i = 0; i < n; ++i) {
      make(i);
      use(i);
    }
    return;
  }
  std::mutex mutex;
  std::condition_variable made_one, room;
  std::vector<int> made(window, -1);  // per slot, the item made there
  int next = 0, used = 0;
  bool stop = false;
  std::exception_ptr error;
  int error_index = n;
  auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      room.wait(lock, [&] { return stop || next >= n || next < used + window; });
      if (stop || next >= n) return;
      const int i = next++;
      lock.unlock();
      try {
        make(i);
      } catch (...) {
        lock.lock();
        // Items are taken in order: every one below i was taken before it
        // and is made to its end.
        if (i < error_index) error = std::current_exception(), error_index = i;
        stop = true;
        made_one.notify_all();
        room.notify_all();
        return;
      }
      lock.lock();
      made[i % window] = i;
      made_one.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < workers; ++t) pool.emplace_back(work);
  auto join = [&] {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    room.notify_all();
    for (std::thread& t : pool) t.join();
  };
  try {
    for (int i = 0; i < n; ++i) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        made_one.wait(lock, [&] { return made[i % window] == i || error_index <= i; });
        if (made[i % window] != i) break;  // an earlier item failed
      }
      use(i);
      {
        const std::lock_guard<std::mutex> lock(mutex);
        used = i + 1;
      }
      room.notify_all();
    }
  } catch (...) {
    join();
    throw;
  }
  join();
  if (error) std::rethrow_exception(error);
}

TaskQueue::TaskQueue(int threads, int capacity) : capacity_(std::max(1, capacity)) {
  for (int t = 0; t < std::max(1, threads); ++t) threads_.emplace_back([this] { Work(); });
}

TaskQueue::~TaskQueue() { Stop(/*drop=*/true); }

void TaskQueue::Submit(std::function<void()> task) {
  std::unique_lock<std::mutex> lock(mutex_);
  has_room_.wait(lock, [&] { return error_ || static_cast<int>(tasks_.size()) < capacity_; });
  if (error_) std::rethrow_exception(error_);
  tasks_.push_back(std::move(task));
  has_task_.notify_one();
}

void TaskQueue::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    has_task_.wait(lock, [&] { return closing_ || !tasks_.empty(); });
    if (tasks_.empty()) return;  // closing, nothing left
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    has_room_.notify_one();
    lock.unlock();
    try {
      task();
      lock.lock();
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      tasks_.clear();
      has_room_.notify_all();
    }
  }
}

void TaskQueue::Stop(bool drop) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    if (drop) tasks_.clear();
  }
  has_task_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void TaskQueue::Finish() {
  Stop(/*drop=*/false);
  if (error_) std::rethrow_exception(error_);
}

}  // namespace cmotion
