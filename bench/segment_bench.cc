// Speed of the background models at 768 x 576 (the size of the sample
// video), per frame, one thread: ViBe's classification and update alone
// (the figure the target names), and each model's whole foreground
// step (shadows, morphology) as `cmotion silhouettes` runs it.
#include <benchmark/benchmark.h>

#include "cmotion/eval/segmentation_study.h"
#include "cmotion/puppet/puppet.h"
#include "cmotion/segment/silhouettes.h"
#include "cmotion/segment/vibe.h"

namespace cmotion {
namespace {

// `cmotion measure segmentation`'s video (200 frames over the generator's
// scene); `steady`: the light unchanged (else it falls to 0.85, which
// ViBe's slow, conservative update lags behind, so that more pixels need
// more of their samples compared).
const SegmentationVideo& TheVideo(bool steady) {
  static const auto make = [](double light_end) {
    puppet::RenderOptions ro;
    ro.size = cv::Size(768, 576);
    SegmentationVideoOptions o;
    o.light_end = light_end;
    return MakeSegmentationVideo(puppet::RenderBackground(ro), o);
  };
  if (steady) {
    static const SegmentationVideo v = make(1.0);
    return v;
  }
  static const SegmentationVideo v = make(SegmentationVideoOptions().light_end);
  return v;
}

void BM_VibeApply(benchmark::State& state) {
  const bool steady = state.range(0) == 1;
  state.SetLabel(steady ? "steady light" : "light falling to 0.85");
  const SegmentationVideo& v = TheVideo(steady);
  Vibe vibe;
  for (const cv::Mat& f : v.frames) vibe.Apply(f);  // initialized and warm
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vibe.Apply(v.frames[k]).data);
    k = (k + 1) % v.frames.size();
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VibeApply)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_Foreground(benchmark::State& state) {
  const SegmentationVideo& v = TheVideo(false);
  SilhouetteOptions so;
  so.method = static_cast<BackgroundMethod>(state.range(0));
  state.SetLabel(BackgroundMethodName(so.method));
  const int n = static_cast<int>(v.frames.size());
  ForegroundStream stream(so, n);
  for (int k = 0; k < n; ++k) stream.Learn(k, v.frames[k]);
  stream.Apply(v.frames[0]);  // the learning finished (ViBe's warm-up) outside the timing
  std::size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stream.Apply(v.frames[k]).data);
    k = (k + 1) % v.frames.size();
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Foreground)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cmotion
