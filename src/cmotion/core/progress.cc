#include "cmotion/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace cmotion {

Progress::Progress(std::string label, int total, bool quiet)
    : label_(std::move(label)),
      total_(std::max(1, total)),
      active_(!quiet && isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

Progress::~Progress() {
  if (active_ && !finished_) std::fputc('\n', stderr);
}

void Progress::Update(int done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  const int width = 30;
  const int filled = width * std::min(done, total_) / total_;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double eta = done > 0 ? seconds * (total_ - done) / done : 0;
  std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d  %.1fs elapsed, %.1fs left ", label_.c_str(), filled,
               "##############################", width - filled, "", done, total_, seconds, eta);
  std::fflush(stderr);
}

void Progress::Finish() {
  if (!active_ || finished_) return;
  Update(total_);
  std::fputc('\n', stderr);
  finished_ = true;
}

}  // namespace cmotion
