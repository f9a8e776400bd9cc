#include "cmotion/render/mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cmotion {

double MinimumAngleDegrees(const TriangleMesh& mesh) {
  double smallest = 180;
  for (Eigen::Index f = 0; f < mesh.triangles.cols(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = mesh.vertices.col(mesh.triangles(k, f));
      const Eigen::Vector2d u = mesh.vertices.col(mesh.triangles((k + 1) % 3, f)) - p;
      const Eigen::Vector2d v = mesh.vertices.col(mesh.triangles((k + 2) % 3, f)) - p;
      const double c = u.dot(v) / (u.norm() * v.norm());
      smallest = std::min(smallest, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi);
    }
  }
  return smallest;
}

}  // namespace cmotion
