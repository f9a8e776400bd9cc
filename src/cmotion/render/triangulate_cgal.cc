// The only translation unit that includes CGAL (compiled once).
#include <map>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/render/mesh.h"

namespace cmotion {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

}  // namespace

void TriangulateOptions::Check() const {
  CMOTION_CHECK(shape_bound > 0 && shape_bound <= 0.25) << "TriangulateOptions.shape_bound";
  CMOTION_CHECK(max_edge_spacings > 0) << "TriangulateOptions.max_edge_spacings";
}

TriangleMesh TriangulateContour(const Contour& contour, const TriangulateOptions& options) {
  options.Check();
  const int n = static_cast<int>(contour.cols());
  if (n < 3 || std::abs(SignedArea2(contour)) < 1e-9) {
    throw InputError("contour", "is degenerate (fewer than 3 points or no area)");
  }
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles(n);
  for (int i = 0; i < n; ++i) handles[i] = cdt.insert(K::Point_2(contour(0, i), contour(1, i)));
  for (int i = 0; i < n; ++i) {
    if (handles[i] == handles[(i + 1) % n]) {
      throw InputError("contour", "has repeated points");
    }
  }
  try {
    for (int i = 0; i < n; ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % n]);
  } catch (const std::exception&) {
    throw InputError("contour", "intersects itself");
  }
  if (static_cast<int>(cdt.number_of_vertices()) != n) {
    throw InputError("contour", "intersects itself (constraints crossed)");
  }
  const double spacing = Perimeter(contour) / n;
  // Without seeds the domain is the bounded region the constraints enclose.
  CGAL::refine_Delaunay_mesh_2(cdt,
                               Criteria(options.shape_bound, options.max_edge_spacings * spacing));

  TriangleMesh mesh;
  std::map<Cdt::Vertex_handle, int> index;
  for (int i = 0; i < n; ++i) index[handles[i]] = i;
  std::vector<Eigen::Vector2d> extra;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (index.count(v) == 0) {
      index[v] = n + static_cast<int>(extra.size());
      extra.emplace_back(v->point().x(), v->point().y());
    }
  }
  mesh.vertices.resize(2, n + static_cast<int>(extra.size()));
  mesh.vertices.leftCols(n) = contour;
  for (std::size_t k = 0; k < extra.size(); ++k) mesh.vertices.col(n + k) = extra[k];
  mesh.boundary_handles = n;
  std::vector<Eigen::Vector3i> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    Eigen::Vector3i t(index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]);
    const Eigen::Vector2d a = mesh.vertices.col(t(0)), b = mesh.vertices.col(t(1)),
                          c = mesh.vertices.col(t(2));
    const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area2 < 0) std::swap(t(1), t(2));
    faces.push_back(t);
  }
  if (faces.empty()) throw InputError("contour", "produced an empty mesh");
  mesh.triangles.resize(3, static_cast<int>(faces.size()));
  for (std::size_t k = 0; k < faces.size(); ++k) mesh.triangles.col(k) = faces[k];
  return mesh;
}

}  // namespace cmotion
