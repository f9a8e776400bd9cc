// Speed of the correspondence stages (paper §II.A.1) on figure contours.
#include <random>

#include <benchmark/benchmark.h>

#include "cmotion/contour/contour.h"
#include "cmotion/match/assignment.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/shape_context.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

// Two consecutive walk frames of the adult figure, as masks.
struct WalkPair {
  cv::Mat image_a, mask_a, image_b, mask_b;
  WalkPair() {
    puppet::SequenceOptions o;
    o.frames = 6;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    puppet::RenderPose(seq.poses[4], o.render, &image_a, &mask_a);
    puppet::RenderPose(seq.poses[5], o.render, &image_b, &mask_b);
  }
};

const WalkPair& Pair() {
  static const WalkPair pair;
  return pair;
}

Contour ContourOf(const cv::Mat& mask, int n) {
  ContourOptions o;
  o.points = n;
  return ExtractContour(mask, o);
}

void BM_ExtractContour(benchmark::State& state) {
  ContourOptions o;
  o.points = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ExtractContour(Pair().mask_a, o));
}
BENCHMARK(BM_ExtractContour)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_ShapeContexts(benchmark::State& state) {
  const Contour a = ContourOf(Pair().mask_a, static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ShapeContexts(a));
}
BENCHMARK(BM_ShapeContexts)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_ChiSquaredCosts(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd ha = ShapeContexts(ContourOf(Pair().mask_a, n));
  const Eigen::MatrixXd hb = ShapeContexts(ContourOf(Pair().mask_b, n));
  for (auto _ : state) benchmark::DoNotOptimize(ChiSquaredCosts(ha, hb));
}
BENCHMARK(BM_ChiSquaredCosts)->Arg(200)->Unit(benchmark::kMicrosecond);

// LAPJV on uniform random costs.
void BM_LapjvRandom(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::MatrixXd c(n, n);
  for (int k = 0; k < c.size(); ++k) c.data()[k] = u(rng);
  for (auto _ : state) benchmark::DoNotOptimize(SolveAssignment(c));
}
BENCHMARK(BM_LapjvRandom)->Arg(200)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);

// LAPJV on the shape-context costs of two figure contours.
void BM_LapjvShapeContext(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd c = ChiSquaredCosts(ShapeContexts(ContourOf(Pair().mask_a, n)),
                                            ShapeContexts(ContourOf(Pair().mask_b, n)));
  for (auto _ : state) benchmark::DoNotOptimize(SolveAssignment(c));
}
BENCHMARK(BM_LapjvShapeContext)->Arg(200)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);

// One frame pair, contours given: eq. 1-4 and the final alignment.
void BM_CorrespondFramePair(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Contour a = ContourOf(Pair().mask_a, n), b = ContourOf(Pair().mask_b, n);
  CorrespondenceOptions o;
  o.subsample = state.range(1) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(Correspond(a, b, o));
}
BENCHMARK(BM_CorrespondFramePair)
    ->Args({200, 0})
    ->Args({200, 1})
    ->ArgNames({"n", "final"})
    ->Unit(benchmark::kMillisecond);

// Two frames of one video with their colours (CorrespondenceOptions::
// appearance_weight): describing both, colours included, and matching.
void BM_CorrespondFramePairColours(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Contour a = ContourOf(Pair().mask_a, n), b = ContourOf(Pair().mask_b, n);
  for (auto _ : state) {
    DescribedContour da = Describe(a), db = Describe(b);
    da.appearance = ContourAppearance(a, Pair().image_a);
    db.appearance = ContourAppearance(b, Pair().image_b);
    benchmark::DoNotOptimize(Correspond(da, db));
  }
}
BENCHMARK(BM_CorrespondFramePairColours)->Arg(200)->ArgName("n")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cmotion
