// Work that is independent per item, spread over the machine's cores.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cmotion {

/// The number of threads ParallelFor uses for `threads` (0: every core).
int ThreadCount(int threads = 0);

/// Calls f(i) for every i in 0..n-1 on up to ThreadCount(threads) threads
/// (the calling thread among them), each i exactly once, in no fixed order;
/// returns when all are done. When f throws, the items not yet begun are
/// skipped and, once every thread has stopped, the exception of the lowest
/// index that threw is rethrown: the one a plain loop would have stopped at,
/// whatever the thread count.
/// Results are the same whatever the thread count as long as each f(i)
/// writes only its own output.
void ParallelFor(int n, const std::function<void(int)>& f, int threads = 0);

/// A pipeline of items made in parallel and used in order: make(i) for
/// every i in 0..n-1 on up to ThreadCount(threads) worker threads, at most
/// `window` items ahead of the last one used; use(i) on the calling thread
/// in order 0, 1, …, each as soon as it is made (make(i) may keep its result
/// in slot i % window). With one thread: make(i), use(i) in turn on the
/// calling thread alone. When make throws, every item below the lowest
/// failing index is still made and used and that exception is rethrown;
/// when use throws, the workers stop and it is rethrown.
void OrderedParallelFor(int n, int window, const std::function<void(int)>& make,
                        const std::function<void(int)>& use, int threads = 0);

/// Tasks run on `threads` background threads, at most `capacity` of them
/// waiting (Submit blocks while that many are queued). Finish waits for all
/// and rethrows the first task's exception; after an exception the tasks
/// not yet begun are dropped and Submit rethrows it. The destructor drops
/// the tasks not begun and waits for the running ones, without rethrowing.
class TaskQueue {
 public:
  TaskQueue(int threads, int capacity);
  ~TaskQueue();
  TaskQueue(const TaskQueue&) = delete;
  TaskQueue& operator=(const TaskQueue&) = delete;
  void Submit(std::function<void()> task);
  void Finish();
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  void Work();
  void Stop(bool drop);
  int capacity_;
  std::mutex mutex_;
  std::condition_variable has_task_, has_room_;
  std::deque<std::function<void()>> tasks_;
  bool closing_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace cmotion
