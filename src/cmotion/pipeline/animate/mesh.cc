#include "cmotion/pipeline/animate/mesh.h"

#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "cmotion/pipeline/animate/result.h"

namespace cmotion {
namespace {

using Clock = std::chrono::steady_clock;

// The photo's triangulation, timed.
TriangleMesh Triangulate(const Contour& contour, AnimateTimings* timings) {
  const auto t0 = Clock::now();
  TriangleMesh mesh = TriangulateContour(contour);
  timings->triangulation = std::chrono::duration<double>(Clock::now() - t0).count();
  return mesh;
}

std::vector<int> BoundaryHandles(const TriangleMesh& mesh) {
  std::vector<int> handles(mesh.boundary_handles);
  for (int i = 0; i < mesh.boundary_handles; ++i) handles[i] = i;
  return handles;
}

}  // namespace

PhotoMesh::PhotoMesh(const Contour& contour, AnimateTimings* timings)
    : mesh_(Triangulate(contour, timings)) {
  const auto t0 = Clock::now();
  arap_ = std::make_unique<const ArapDeformer>(mesh_, BoundaryHandles(mesh_));
  timings->arap_factor = std::chrono::duration<double>(Clock::now() - t0).count();
  timings->mesh = timings->triangulation + timings->arap_factor;
}

Points2 PhotoMesh::Deform(int t, const Points2& targets) const {
  return t == 0 ? mesh_.vertices : arap_->Solve(targets);
}

double ShareOutside(const Points2& vertices, cv::Size size) {
  if (vertices.cols() == 0) return 0;
  int outside = 0;
  for (int v = 0; v < vertices.cols(); ++v) {
    outside += vertices(0, v) < -2 || vertices(1, v) < -2 || vertices(0, v) > size.width + 1 ||
               vertices(1, v) > size.height + 1;
  }
  return static_cast<double>(outside) / vertices.cols();
}

void DrawMesh(const TriangleMesh& mesh, const Points2& vertices, cv::Mat* frame) {
  constexpr int kShift = 4;  // sub-pixel line ends
  auto at = [&](int v) {
    return cv::Point(static_cast<int>(std::lround(vertices(0, v) * (1 << kShift))),
                     static_cast<int>(std::lround(vertices(1, v) * (1 << kShift))));
  };
  for (Eigen::Index f = 0; f < mesh.triangles.cols(); ++f) {
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.triangles(e, f), b = mesh.triangles((e + 1) % 3, f);
      if (a > b) continue;  // interior edges are shared: draw once
      cv::line(*frame, at(a), at(b), cv::Scalar(255, 255, 255, 255), 1, cv::LINE_AA, kShift);
    }
  }
  const int n = mesh.boundary_handles;
  for (int i = 0; i < n; ++i) {
    cv::line(*frame, at(i), at((i + 1) % n), cv::Scalar(0, 0, 255, 255), 1, cv::LINE_AA, kShift);
  }
}

}  // namespace cmotion
