// Speed of the correspondence stages (paper §II.A.1) on figure contours.
#include <algorithm>
#include <random>

#include <benchmark/benchmark.h>

#include "cmotion/contour/contour.h"
#include "cmotion/match/assignment.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/shape_context.h"
#include "cmotion/match/tps.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

// Two walk frames of the adult figure, with their masks.
struct WalkPair {
  cv::Mat image_a, mask_a, image_b, mask_b;
  WalkPair(int ta, int tb) {
    puppet::SequenceOptions o;
    o.frames = std::max(ta, tb) + 1;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    puppet::RenderPose(seq.poses[ta], o.render, &image_a, &mask_a);
    puppet::RenderPose(seq.poses[tb], o.render, &image_b, &mask_b);
  }
};

// Two consecutive frames.
const WalkPair& Pair() {
  static const WalkPair pair(4, 5);
  return pair;
}

// Frames 1 and 6: the lower legs crossed inside one blob, then apart, the
// leg that was behind now in front (a pair the crossed-limbs step
// realigns; correspondence_test.cc checks that it does).
const WalkPair& CrossingPair() {
  static const WalkPair pair(1, 6);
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

// A thin-plate spline fitted on 100 of a contour's points (their matches
// on the next frame, λ = 5) and applied to all 200: the fit's cubic solve
// and the kernel evaluations (a frame pair's two fits use 25 points).
void BM_ThinPlateSpline(benchmark::State& state) {
  const Contour a = ContourOf(Pair().mask_a, 200), b = ContourOf(Pair().mask_b, 200);
  Points2 src(2, 100), dst(2, 100);
  for (int k = 0; k < 100; ++k) src.col(k) = a.col(2 * k), dst.col(k) = b.col(2 * k);
  for (auto _ : state) {
    const ThinPlateSpline tps(src, dst, 5.0);
    benchmark::DoNotOptimize(tps.Apply(a));
  }
}
BENCHMARK(BM_ThinPlateSpline)->Unit(benchmark::kMicrosecond);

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
// appearance_weight): describing both, colours included, and matching;
// frames 1 apart, and 5 apart with crossed legs.
void BM_CorrespondFramePairColours(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const WalkPair& pair = state.range(1) == 1 ? Pair() : CrossingPair();
  const Contour a = ContourOf(pair.mask_a, n), b = ContourOf(pair.mask_b, n);
  for (auto _ : state) {
    DescribedContour da = Describe(a), db = Describe(b);
    da.appearance = ContourAppearance(a, pair.image_a);
    db.appearance = ContourAppearance(b, pair.image_b);
    benchmark::DoNotOptimize(Correspond(da, db));
  }
}
BENCHMARK(BM_CorrespondFramePairColours)
    ->Args({200, 1})
    ->Args({200, 5})
    ->ArgNames({"n", "apart"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cmotion
