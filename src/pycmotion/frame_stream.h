// A run of the library that hands out its frames one at a time to Python
// (cmotion.animate_frames): the run goes on a thread of its own, a couple
// of frames ahead of the caller at most, so that memory stays flat in the
// number of frames.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <pybind11/pybind11.h>
#include <opencv2/core.hpp>

namespace cmotion::py_module {

namespace py = pybind11;

class FrameStream {
 public:
  /// Receives frame t (in order) and its mask; blocks while the caller is
  /// `capacity` frames behind.
  using Sink = std::function<void(int, const cv::Mat&, const cv::Mat&)>;
  /// The run: it calls the sink for every frame and returns run.json's text.
  using Job = std::function<std::string(const Sink&)>;

  /// Starts `job` on its own thread (call with the GIL held).
  explicit FrameStream(Job job, int capacity = 2);
  /// Stops the run if it is not done (its next frame throws) and waits.
  ~FrameStream();
  FrameStream(const FrameStream&) = delete;
  FrameStream& operator=(const FrameStream&) = delete;

  /// The next (frame, mask) as numpy arrays; waits without the GIL. Raises
  /// StopIteration after the last, or the run's own error.
  py::tuple Next();
  /// run.json's text once the run is done (RuntimeError before).
  std::string Report() const;
  /// Stops the run and waits for its thread (Python's generator close()).
  void Close();

 private:
  struct Item {
    cv::Mat frame, mask;
  };
  void Run(const Job& job);

  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> items_;
  bool done_ = false, cancelled_ = false;
  std::exception_ptr error_;
  std::string report_;
  std::thread thread_;
};

/// Adds the FrameStream class to `m`.
void BindFrameStream(py::module_& m);

}  // namespace cmotion::py_module
