#include "cmotion/pipeline/animate/sink.h"

#include <chrono>
#include <vector>

#include "cmotion/core/parallel.h"
#include "cmotion/pipeline/animate/frame.h"

namespace cmotion {
namespace {

void AddSeconds(const FrameSeconds& s, AnimateTimings* tm) {
  tm->synthesis += s.synthesis;
  tm->arap_solve += s.arap_solve;
  tm->texture += s.texture;
  tm->carve += s.carve;
  tm->check += s.check;
  tm->composite += s.composite;
}

}  // namespace

void StreamFrames(int frames, int threads, const std::function<MadeFrame(int)>& make,
                  const FrameSink& sink, const std::function<void(int, int)>& progress,
                  AnimateResult* result) {
  const int window = threads == 1 ? 1 : 3 * threads;
  std::vector<MadeFrame> made(window);
  double outside_at_start = 0;
  OrderedParallelFor(
      frames, window, [&](int t) { made[t % window] = make(t); },
      [&](int t) {
        MadeFrame& done = made[t % window];
        // Leaving the picture: a tenth more of the mesh's vertices outside
        // it than in the photo itself (where a person cut by its edge
        // already has some there, and would otherwise "leave" at the first
        // move).
        if (t == 0) outside_at_start = done.outside;
        if (result->leaves_picture_at < 0 && done.outside > outside_at_start + 0.1) {
          result->leaves_picture_at = t;
        }
        result->checks.push_back(done.check);
        AddSeconds(done.seconds, &result->timings);
        const auto t0 = std::chrono::steady_clock::now();
        sink(t, done.frame, done.mask);
        result->timings.sink +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        done = MadeFrame{};
        if (progress) progress(t + 1, frames);
      },
      threads);
}

}  // namespace cmotion
