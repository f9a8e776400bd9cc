// A progress bar for long runs, drawn on stderr only when it is a terminal.
#pragma once

#include <chrono>
#include <string>

namespace cmotion {

class Progress {
 public:
  /// `total` steps labelled `label`; silent when `quiet` or stderr is not a
  /// terminal.
  Progress(std::string label, int total, bool quiet = false);
  ~Progress();
  /// The number of steps, when it is known only once the work has begun.
  void SetTotal(int total) { total_ = total; }
  /// Marks `done` steps complete (redraws at most ~20 times a second).
  void Update(int done);
  /// Completes the bar and ends its line.
  void Finish();

 private:
  std::string label_;
  int total_;
  bool active_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace cmotion
