// Randomised pairs of prisms and random point clouds against CGAL with exact
// constructions (test only: libice's geometry does not use CGAL). The exact
// overlap is the convex hull of the exact candidate vertices of A n B:
// vertices of either body inside the other, and crossings of either body's
// edges with the other's face planes.
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include "shapes.hpp"

using namespace ice;

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

struct ExactConvex {
  std::vector<Point> points;
  std::vector<K::Plane_3> planes;  // negative side = inside
  std::vector<std::pair<Point, Point>> edges;
};

ExactConvex exact_hull(const std::vector<Point>& pts) {
  ExactConvex c;
  Mesh m;
  CGAL::convex_hull_3(pts.begin(), pts.end(), m);
  K::FT x = 0, y = 0, z = 0;
  for (auto v : m.vertices()) {
    c.points.push_back(m.point(v));
    x += m.point(v).x();
    y += m.point(v).y();
    z += m.point(v).z();
  }
  const double n = static_cast<double>(c.points.size());
  const Point inner(x / n, y / n, z / n);
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    K::Plane_3 pl(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
    if (pl.has_on_positive_side(inner)) pl = pl.opposite();
    c.planes.push_back(pl);
  }
  for (auto e : m.edges()) {
    auto h = m.halfedge(e);
    c.edges.emplace_back(m.point(m.source(h)), m.point(m.target(h)));
  }
  return c;
}

ExactConvex exact_body(const ConvexPolyhedron& p) {
  std::vector<Point> pts;
  for (const Vec3& v : p.vertices) pts.emplace_back(v.x(), v.y(), v.z());
  return exact_hull(pts);
}

bool inside(const ExactConvex& c, const Point& p) {
  for (const auto& pl : c.planes)
    if (pl.has_on_positive_side(p)) return false;
  return true;
}

void add_crossings(const ExactConvex& e, const ExactConvex& f, std::vector<Point>& out) {
  for (const auto& [p, q] : e.edges)
    for (const auto& pl : f.planes) {
      const auto sp = pl.oriented_side(p), sq = pl.oriented_side(q);
      if (sp == CGAL::ON_ORIENTED_BOUNDARY || sq == CGAL::ON_ORIENTED_BOUNDARY || sp == sq) continue;
      const auto x = CGAL::intersection(K::Segment_3(p, q), pl);
      if (!x) continue;
      if (const Point* ip = boost::get<Point>(&*x); ip && inside(f, *ip)) out.push_back(*ip);
    }
}

struct ExactOverlap {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
};

ExactOverlap exact_overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  const ExactConvex ea = exact_body(a), eb = exact_body(b);
  std::vector<Point> cand;
  for (const Point& p : ea.points)
    if (inside(eb, p)) cand.push_back(p);
  for (const Point& p : eb.points)
    if (inside(ea, p)) cand.push_back(p);
  add_crossings(ea, eb, cand);
  add_crossings(eb, ea, cand);
  ExactOverlap r;
  if (cand.size() < 4) return r;
  Mesh m;
  CGAL::convex_hull_3(cand.begin(), cand.end(), m);
  if (m.number_of_faces() < 4) return r;
  const Point o = *m.points().begin();
  K::FT vol6 = 0, mx = 0, my = 0, mz = 0;
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    const Point p = m.point(m.source(h)), q = m.point(m.target(h)), s = m.point(m.target(m.next(h)));
    const K::FT det = CGAL::determinant(p - o, q - o, s - o);
    vol6 += det;
    mx += det * (o.x() + p.x() + q.x() + s.x());
    my += det * (o.y() + p.y() + q.y() + s.y());
    mz += det * (o.z() + p.z() + q.z() + s.z());
  }
  r.volume = CGAL::to_double(vol6 / 6);
  if (r.volume > 0)
    r.centroid = Vec3(CGAL::to_double(mx / (4 * vol6)), CGAL::to_double(my / (4 * vol6)), CGAL::to_double(mz / (4 * vol6)));
  return r;
}

}  // namespace

TEST_CASE("random prism pairs match CGAL exact overlap volume and centroid", "[geometry][intersect][cgal]") {
  std::mt19937_64 rng(2024);
  int overlapping = 0, separate = 0;
  for (int k = 0; k < 60; ++k) {
    const auto a = test::random_prism(rng, Vec3(5.0, -2.0, 0.0), 0.05);
    const auto b = test::random_prism(rng, Vec3(5.5, -2.0, 0.0), 0.4);
    const auto o = intersect(a, b);
    const auto ex = exact_overlap(a, b);
    INFO("pair " << k << ": kernel " << o.volume << ", CGAL " << ex.volume);
    if (ex.volume > 0.0) {
      ++overlapping;
      CHECK(std::abs(o.volume - ex.volume) <= 1e-9 * ex.volume);
      CHECK((o.centroid - ex.centroid).norm() <= 1e-9);
    } else {
      ++separate;
      CHECK(o.volume == 0.0);
    }
  }
  CHECK(overlapping >= 40);  // the sample must exercise overlaps
}

TEST_CASE("convex hull of random point clouds matches CGAL", "[geometry][hull][cgal]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    std::vector<Vec3> pts;
    const int n = 4 + k;
    for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), 0.5 * u(rng), 0.2 * u(rng) + 3.0);
    const auto hull = ConvexPolyhedron::from_points(pts);
    hull.validate();
    std::vector<Point> ep;
    for (const Vec3& v : pts) ep.emplace_back(v.x(), v.y(), v.z());
    const ExactConvex ex = exact_hull(ep);
    CHECK(hull.vertices.size() == ex.points.size());
    // Same volume: the exact hull of the kernel's vertices against the exact hull of all points.
    const auto m = mass_properties(hull);
    Mesh mesh;
    CGAL::convex_hull_3(ep.begin(), ep.end(), mesh);
    const Point o = *mesh.points().begin();
    K::FT vol6 = 0;
    for (auto f : mesh.faces()) {
      auto h = mesh.halfedge(f);
      vol6 += CGAL::determinant(mesh.point(mesh.source(h)) - o, mesh.point(mesh.target(h)) - o,
                                mesh.point(mesh.target(mesh.next(h))) - o);
    }
    CHECK(m.volume == Approx(CGAL::to_double(vol6 / 6)).epsilon(1e-12));
  }
}

TEST_CASE("near-coplanar neighbours of one sheet match CGAL", "[geometry][intersect][cgal]") {
  // Hexagonal cells of a honeycomb sheet share top and bottom planes and
  // walls. Push a neighbour into the cell by delta and turn it by a tiny
  // angle: the volume must stay continuous through the coplanar rule.
  const double s = 0.1, h = 0.045, apothem = s * std::sqrt(0.75);
  const auto cell = ConvexPolyhedron::prism(test::regular_polygon(6, s, pi / 6), 0.0, h);  // flat walls at +-x
  for (double delta : {0.0, 1e-14, 1e-11, 1e-7, 1e-3}) {
    for (double angle : {0.0, 1e-13, 1e-10, 1e-6}) {
      for (const Vec3& axis : {Vec3(Vec3::UnitZ()), Vec3(Vec3(0.3, 1.0, 0.2).normalized())}) {
        const Mat3 R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
        const Vec3 c(2 * apothem - delta, 0.0, 0.0);
        const auto b = cell.transformed(R, c);
        const auto o = intersect(cell, b);
        const auto ex = exact_overlap(cell, b);
        INFO("delta " << delta << " angle " << angle << " axis " << axis.transpose() << ": kernel " << o.volume
                      << ", CGAL " << ex.volume);
        REQUIRE(std::isfinite(o.volume));
        CHECK(o.volume >= 0.0);
        // Absolute error allowed: the coplanar tolerance times the wall area.
        CHECK(std::abs(o.volume - ex.volume) <= 1e-9 * ex.volume + 1e-12 * (2 * s * h) * (1.0 + 2 * apothem));
      }
    }
  }
}
