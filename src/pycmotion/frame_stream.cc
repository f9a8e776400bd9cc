#include "frame_stream.h"

#include "arrays.h"

namespace cmotion::py_module {
namespace {

// Thrown into the run by the sink once the caller has let the stream go.
struct Cancelled {};

}  // namespace

FrameStream::FrameStream(Job job, int capacity)
    : capacity_(static_cast<std::size_t>(std::max(1, capacity))) {
  thread_ = std::thread([this, job = std::move(job)] { Run(job); });
}

FrameStream::~FrameStream() { Close(); }

void FrameStream::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
    items_.clear();
  }
  changed_.notify_all();
  if (thread_.joinable()) {
    // The run may be waiting for the GIL (a progress callback): let it go.
    if (PyGILState_Check()) {
      py::gil_scoped_release release;
      thread_.join();
    } else {
      thread_.join();
    }
  }
}

void FrameStream::Run(const Job& job) {
  const Sink sink = [this](int, const cv::Mat& frame, const cv::Mat& mask) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return cancelled_ || items_.size() < capacity_; });
    if (cancelled_) throw Cancelled();
    items_.push_back({frame.clone(), mask.clone()});
    changed_.notify_all();
  };
  std::string report;
  std::exception_ptr error;
  try {
    report = job(sink);
  } catch (const Cancelled&) {
  } catch (...) {
    error = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  report_ = std::move(report);
  error_ = error;
  done_ = true;
  changed_.notify_all();
}

py::tuple FrameStream::Next() {
  Item item;
  {
    py::gil_scoped_release release;
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !items_.empty() || done_; });
    if (!items_.empty()) {
      item = std::move(items_.front());
      items_.pop_front();
      changed_.notify_all();
    }
  }
  if (item.frame.empty()) {
    if (error_) std::rethrow_exception(error_);
    throw py::stop_iteration();
  }
  return py::make_tuple(ArrayFromImage(item.frame), ArrayFromImage(item.mask));
}

std::string FrameStream::Report() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!done_ || error_) throw std::runtime_error("the run has not finished");
  return report_;
}

void BindFrameStream(py::module_& m) {
  py::class_<FrameStream>(m, "FrameStream")
      .def("__iter__", [](FrameStream& s) -> FrameStream& { return s; })
      .def("__next__", &FrameStream::Next)
      .def("report", &FrameStream::Report)
      .def("close", &FrameStream::Close);
}

}  // namespace cmotion::py_module
