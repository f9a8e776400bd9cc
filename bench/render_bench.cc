// Speed of object texture rendering (paper §II.B.2, Table I's OMS column):
// ARAP deformation of the photo's mesh and the texture transfer, per frame,
// for a 556 x 818 photo.
#include <benchmark/benchmark.h>

#include "cmotion/contour/contour.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion {
namespace {

struct Photo {
  cv::Mat image;
  TriangleMesh mesh;
  std::vector<int> handles;
  Points2 targets;  // the next walk frame's contour points
  Photo() {
    puppet::SequenceOptions o;
    o.motion = "walk";
    o.frames = 2;
    o.render.size = cv::Size(556, 818);
    o.timing.travel = 0;
    const puppet::Sequence seq = puppet::GenerateSequence(o);
    cv::Mat mask, mask1;
    puppet::RenderPose(seq.poses[0], o.render, &image, &mask);
    puppet::RenderPose(seq.poses[1], o.render, nullptr, &mask1);
    const Contour c0 = ExtractContour(mask), c1 = ExtractContour(mask1);
    mesh = TriangulateContour(c0);
    for (int i = 0; i < mesh.boundary_handles; ++i) handles.push_back(i);
    targets = c1;
  }
};
const Photo& ThePhoto() {
  static const Photo p;
  return p;
}

void BM_Triangulate(benchmark::State& state) {
  const Contour c = ThePhoto().mesh.vertices.leftCols(ThePhoto().mesh.boundary_handles);
  for (auto _ : state) benchmark::DoNotOptimize(TriangulateContour(c).triangles.data());
  state.counters["vertices"] = static_cast<double>(ThePhoto().mesh.vertices.cols());
}
BENCHMARK(BM_Triangulate)->Unit(benchmark::kMillisecond);

void BM_ArapPrecompute(benchmark::State& state) {
  for (auto _ : state) ArapDeformer arap(ThePhoto().mesh, ThePhoto().handles);
}
BENCHMARK(BM_ArapPrecompute)->Unit(benchmark::kMillisecond);

// Per frame: ARAP solve (both steps, back-substitution) + texture transfer.
void BM_OmsPerFrame(benchmark::State& state) {
  const Photo& p = ThePhoto();
  const ArapDeformer arap(p.mesh, p.handles);
  TextureOptions t;
  t.supersample = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const Points2 v = arap.Solve(p.targets);
    benchmark::DoNotOptimize(RenderTexture(p.image, p.mesh, v, p.image.size(), t).data);
  }
}
BENCHMARK(BM_OmsPerFrame)->Arg(1)->Arg(2)->ArgName("supersample")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cmotion
