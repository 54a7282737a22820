#include "mesh/voronoi.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "ice/types.hpp"

namespace ice::mesh_detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
using Point = K::Point_2;

Vec2 circumcentre(const Vec2& a, const Vec2& b0, const Vec2& c0) {
  const Vec2 b = b0 - a, c = c0 - a;
  const double d = 2.0 * cross(b, c);
  const double bb = b.squaredNorm(), cc = c.squaredNorm();
  return a + Vec2((c.y() * bb - b.y() * cc) / d, (b.x() * cc - c.x() * bb) / d);
}
}  // namespace

std::vector<CellPolygon> voronoi_cells(const std::vector<Vec2>& generators, const Box& extent) {
  const int n = static_cast<int>(generators.size());
  std::vector<std::pair<Point, int>> points;
  points.reserve(generators.size() + 8);
  for (int i = 0; i < n; ++i) points.emplace_back(Point(generators[i].x(), generators[i].y()), i);
  // Every point of the region is within `diam` of some generator and more
  // than 9 diam from every dummy, so the dummies never own region points.
  const Vec2 c = 0.5 * (extent.lo + extent.hi);
  const double diam = std::max((extent.hi - extent.lo).norm(), 1e-30);
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * pi * k / 8;
    points.emplace_back(Point(c.x() + 10 * diam * std::cos(a), c.y() + 10 * diam * std::sin(a)), label::unknown);
  }
  Delaunay dt;
  dt.insert(points.begin(), points.end());
  if (static_cast<int>(dt.number_of_vertices()) != n + 8)
    throw Error("two element generators coincide (internal meshing failure)");

  std::vector<Vec2> centres;
  centres.reserve(dt.number_of_faces());
  auto to_vec = [](const Point& p) { return Vec2(p.x(), p.y()); };
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    f->info() = static_cast<int>(centres.size());
    centres.push_back(circumcentre(to_vec(f->vertex(0)->point()), to_vec(f->vertex(1)->point()),
                                   to_vec(f->vertex(2)->point())));
  }
  std::vector<Delaunay::Vertex_handle> handle(static_cast<size_t>(n));
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    if (v->info() >= 0) handle[static_cast<size_t>(v->info())] = v;

  std::vector<CellPolygon> cells(static_cast<size_t>(n));
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const auto v = handle[static_cast<size_t>(i)];
    CellPolygon& cell = cells[static_cast<size_t>(i)];
    // Walk the faces around v counter-clockwise; the edge from face f's
    // centre to the next face's centre is dual to the Delaunay edge (v, w),
    // w = f->vertex(cw(index of v)).
    const auto start = v->face();
    auto f = start;
    do {
      const int iv = f->index(v);
      cell.v.push_back(centres[static_cast<size_t>(f->info())]);
      cell.label.push_back(f->vertex(Delaunay::cw(iv))->info());
      f = f->neighbor(Delaunay::ccw(iv));
    } while (f != start);
    remove_duplicate_vertices(cell);
  }
  return cells;
}

}  // namespace ice::mesh_detail
