// Speed of the contour-manifold construction (paper §II.A.2, Table I's CMC
// column) and of the Isomap and LLE baselines on the same graph.
#include <benchmark/benchmark.h>

#include "cmotion/contour/contour.h"
#include "cmotion/eval/manifold_study.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/manifold/isomap_lle.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

std::vector<Points2> WalkTrajectories(int frames, int points) {
  ManifoldStudyOptions o;
  o.frames = frames;
  o.points = points;
  o.damaged_frames = 0;
  std::vector<Points2> clean, damaged;
  StudyTrajectories("walk", o, &clean, &damaged);
  return damaged;  // with segmentation-like jitter
}

// Manifold construction alone (graph, weights, PCA, OLPP, embedding,
// back-projection) for m frames of n points; time per frame as a counter.
void BM_ContourManifold(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  const std::vector<Points2> traj = WalkTrajectories(m, n);
  for (auto _ : state) benchmark::DoNotOptimize(ContourManifold(traj, {}).embedding().data());
  state.counters["time_per_frame"] = benchmark::Counter(
      m, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContourManifold)
    ->Args({100, 200})
    ->ArgNames({"m", "n"})
    ->Unit(benchmark::kMillisecond);

// The paper's CMC: contours given, correspondence chained through the frames
// and the manifold built on the trajectories.
void BM_CmcCorrespondenceAndManifold(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  puppet::SequenceOptions o;
  o.frames = m;
  o.timing.travel = 0.3;
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  ContourOptions co;
  co.points = n;
  std::vector<Contour> contours;
  for (const puppet::Pose& pose : seq.poses) {
    cv::Mat mask;
    puppet::RenderPose(pose, o.render, nullptr, &mask);
    contours.push_back(ExtractContour(mask, co));
  }
  for (auto _ : state) {
    const auto traj = ChainTrajectories(contours, {}, ChainMode::kOwnSamples);
    benchmark::DoNotOptimize(ContourManifold(traj, {}).embedding().data());
  }
  state.counters["time_per_frame"] = benchmark::Counter(
      m, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CmcCorrespondenceAndManifold)
    ->Args({100, 200})
    ->ArgNames({"m", "n"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// OLPP, Isomap and LLE on the same nodes (window features) and the same
// neighbourhoods (the contour graph), m = 20 frames of n = 50 points.
struct GraphProblem {
  Eigen::MatrixXd features;
  Neighbourhoods neighbours;
  std::vector<Points2> traj;
  GraphProblem() : traj(WalkTrajectories(20, 50)) {
    features = NodeFeatures(traj, {});
    neighbours = GraphNeighbourhoods(ContourGraph(20, 50));
  }
};
const GraphProblem& Problem() {
  static const GraphProblem p;
  return p;
}

void BM_GraphOlpp(benchmark::State& state) {
  const auto& traj = Problem().traj;
  for (auto _ : state) benchmark::DoNotOptimize(ContourManifold(traj, {}).embedding().data());
}
BENCHMARK(BM_GraphOlpp)->Unit(benchmark::kMillisecond);

void BM_GraphIsomap(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(IsomapEmbedding(Problem().features, Problem().neighbours, 6).data());
  }
}
BENCHMARK(BM_GraphIsomap)->Unit(benchmark::kMillisecond);

void BM_GraphLle(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(LleEmbedding(Problem().features, Problem().neighbours, 6).data());
  }
}
BENCHMARK(BM_GraphLle)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cmotion
