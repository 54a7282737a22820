#include "mesh/voronoi.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <numeric>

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

struct VoronoiDiagram::Impl {
  Box extent;
  Delaunay dt;
  std::vector<std::size_t> order;
  std::vector<Vec2> centres;
  std::vector<Delaunay::Vertex_handle> handle;
};

VoronoiDiagram::VoronoiDiagram(const Box& extent) : impl_(std::make_unique<Impl>()) { impl_->extent = extent; }
VoronoiDiagram::~VoronoiDiagram() = default;

void VoronoiDiagram::build(const std::vector<Vec2>& g) {
  Impl& d = *impl_;
  const int n = static_cast<int>(g.size());
  std::vector<Point> pts;
  pts.reserve(g.size());
  for (const auto& p : g) pts.emplace_back(p.x(), p.y());
  if (static_cast<int>(d.order.size()) != n) {
    d.order.resize(static_cast<size_t>(n));
    std::iota(d.order.begin(), d.order.end(), std::size_t{0});
    using Traits = CGAL::Spatial_sort_traits_adapter_2<K, CGAL::Pointer_property_map<Point>::type>;
    CGAL::spatial_sort(d.order.begin(), d.order.end(), Traits(CGAL::make_property_map(pts)));
  }
  d.dt.clear();
  // Every point of the region is within `diam` of some generator and more
  // than 9 diam from every dummy, so the dummies never own region points.
  const Vec2 c = 0.5 * (d.extent.lo + d.extent.hi);
  const double diam = std::max((d.extent.hi - d.extent.lo).norm(), 1e-30);
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * pi * k / 8;
    d.dt.insert(Point(c.x() + 10 * diam * std::cos(a), c.y() + 10 * diam * std::sin(a)))->info() = label::unknown;
  }
  d.handle.assign(static_cast<size_t>(n), Delaunay::Vertex_handle());
  Delaunay::Face_handle hint;
  for (std::size_t i : d.order) {
    const auto v = d.dt.insert(pts[i], hint);
    v->info() = static_cast<int>(i);
    d.handle[i] = v;
    hint = v->face();
  }
  if (static_cast<int>(d.dt.number_of_vertices()) != n + 8)
    throw Error("two element generators coincide (internal meshing failure)");
  d.centres.clear();
  d.centres.reserve(d.dt.number_of_faces());
  auto to_vec = [](const Point& p) { return Vec2(p.x(), p.y()); };
  for (auto f = d.dt.finite_faces_begin(); f != d.dt.finite_faces_end(); ++f) {
    f->info() = static_cast<int>(d.centres.size());
    d.centres.push_back(circumcentre(to_vec(f->vertex(0)->point()), to_vec(f->vertex(1)->point()),
                                     to_vec(f->vertex(2)->point())));
  }
}

void VoronoiDiagram::cell(int i, CellPolygon& cell) const {
  const Impl& d = *impl_;
  const auto v = d.handle[static_cast<size_t>(i)];
  cell.v.clear();
  cell.label.clear();
  // Walk the faces around v counter-clockwise; the edge from face f's
  // centre to the next face's centre is dual to the Delaunay edge (v, w),
  // w = f->vertex(cw(index of v)).
  const auto start = v->face();
  auto f = start;
  do {
    const int iv = f->index(v);
    cell.v.push_back(d.centres[static_cast<size_t>(f->info())]);
    cell.label.push_back(f->vertex(Delaunay::cw(iv))->info());
    f = f->neighbor(Delaunay::ccw(iv));
  } while (f != start);
  remove_duplicate_vertices(cell);
}

}  // namespace ice::mesh_detail
