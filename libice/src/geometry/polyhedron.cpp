// Construction of convex polyhedra from prisms and boxes, rigid transforms,
// validation and bounding spheres.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "ice/geometry.hpp"

namespace ice {

namespace {

std::string str(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

ConvexPolyhedron ConvexPolyhedron::prism(std::span<const Vec2> plan, double z_bottom, double z_top) {
  const int n = static_cast<int>(plan.size());
  if (n < 3) throw Error("prism: plan polygon needs at least 3 vertices, got " + std::to_string(n));
  if (!std::isfinite(z_bottom) || !std::isfinite(z_top) || !(z_top > z_bottom))
    throw Error("prism: z_top (" + str(z_top) + ") must be finite and above z_bottom (" + str(z_bottom) + ")");
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!plan[i].allFinite()) throw Error("prism: plan vertex " + std::to_string(i) + " is not finite");
    scale = std::max(scale, (plan[i] - plan[0]).norm());
  }
  const double len_tol = 1e-12 * std::max(scale, 1e-300);
  for (int i = 0; i < n; ++i) {
    const Vec2 e = plan[(i + 1) % n] - plan[i];
    if (e.norm() <= len_tol)
      throw Error("prism: plan vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                  " coincide");
  }
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) area2 += cross2(plan[i], plan[(i + 1) % n]);
  if (!(area2 > 1e-12 * scale * scale)) {
    if (area2 < -1e-12 * scale * scale)
      throw Error("prism: plan polygon is clockwise; give it counter-clockwise seen from +z");
    throw Error("prism: plan polygon has zero area");
  }
  // Convex and simple: every vertex on or left of every edge.
  for (int i = 0; i < n; ++i) {
    const Vec2 a = plan[i], e = plan[(i + 1) % n] - a;
    const double el = e.norm();
    for (int k = 0; k < n; ++k) {
      if (cross2(e, plan[k] - a) / el < -len_tol * 10)
        throw Error("prism: plan polygon is not convex (vertex " + std::to_string(k) + " lies right of edge " +
                    std::to_string(i) + ")");
    }
  }

  ConvexPolyhedron p;
  p.vertices.reserve(2 * n);
  for (int i = 0; i < n; ++i) p.vertices.emplace_back(plan[i].x(), plan[i].y(), z_bottom);
  for (int i = 0; i < n; ++i) p.vertices.emplace_back(plan[i].x(), plan[i].y(), z_top);
  p.faces.reserve(n + 2);
  p.planes.reserve(n + 2);
  std::vector<int> bottom(n), top(n);
  for (int i = 0; i < n; ++i) {
    bottom[i] = n - 1 - i;  // clockwise from above = counter-clockwise from below
    top[i] = n + i;
  }
  p.faces.push_back(bottom);
  p.planes.push_back({-Vec3::UnitZ(), -z_bottom});
  p.faces.push_back(top);
  p.planes.push_back({Vec3::UnitZ(), z_top});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    p.faces.push_back({i, j, n + j, n + i});
    const Vec2 e = plan[j] - plan[i];
    const Vec3 normal = Vec3(e.y(), -e.x(), 0.0).normalized();
    // Offset from both edge ends averaged: exact for the common case of an
    // axis-aligned edge, symmetric otherwise.
    const double off = 0.5 * (normal.x() * (plan[i].x() + plan[j].x()) + normal.y() * (plan[i].y() + plan[j].y()));
    p.planes.push_back({normal, off});
  }
  return p;
}

ConvexPolyhedron ConvexPolyhedron::box(const Vec3& lo, const Vec3& hi) {
  if (!lo.allFinite() || !hi.allFinite() || !(hi.x() > lo.x()) || !(hi.y() > lo.y()) || !(hi.z() > lo.z()))
    throw Error("box: hi must exceed lo in x, y and z (and both be finite)");
  const Vec2 plan[4] = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  return prism(plan, lo.z(), hi.z());
}

ConvexPolyhedron ConvexPolyhedron::transformed(const Mat3& R, const Vec3& t) const {
  ConvexPolyhedron p;
  p.vertices.resize(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) p.vertices[i] = R * vertices[i] + t;
  p.faces = faces;
  p.planes.resize(planes.size());
  for (size_t i = 0; i < planes.size(); ++i) {
    const Vec3 n = R * planes[i].normal;
    p.planes[i] = {n, planes[i].offset + n.dot(t)};
  }
  return p;
}

BoundingSphere bounding_sphere(const ConvexPolyhedron& p) {
  BoundingSphere s;
  if (p.vertices.empty()) return s;
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : p.vertices) c += v;
  c /= static_cast<double>(p.vertices.size());
  double r2 = 0.0;
  for (const Vec3& v : p.vertices) r2 = std::max(r2, (v - c).squaredNorm());
  s.center = c;
  s.radius = std::sqrt(r2);
  return s;
}

void ConvexPolyhedron::validate(double tol) const {
  if (vertices.empty()) throw Error("polyhedron is empty (no vertices)");
  if (faces.size() < 4) throw Error("polyhedron has " + std::to_string(faces.size()) + " faces; at least 4 needed");
  if (planes.size() != faces.size())
    throw Error("polyhedron has " + std::to_string(faces.size()) + " faces but " + std::to_string(planes.size()) +
                " planes");
  const int nv = static_cast<int>(vertices.size());
  Vec3 lo = vertices[0], hi = vertices[0];
  for (int i = 0; i < nv; ++i) {
    if (!vertices[i].allFinite()) throw Error("polyhedron vertex " + std::to_string(i) + " is not finite");
    lo = lo.cwiseMin(vertices[i]);
    hi = hi.cwiseMax(vertices[i]);
  }
  const double size = (hi - lo).norm();
  const double ltol = tol * std::max(1.0, size);
  std::map<std::pair<int, int>, int> edge_use;
  for (size_t f = 0; f < faces.size(); ++f) {
    const std::string fname = "polyhedron face " + std::to_string(f);
    const auto& loop = faces[f];
    if (loop.size() < 3) throw Error(fname + " has fewer than 3 vertices");
    for (int v : loop)
      if (v < 0 || v >= nv) throw Error(fname + " refers to vertex " + std::to_string(v) + " which does not exist");
    const Plane& pl = planes[f];
    if (!pl.normal.allFinite() || !std::isfinite(pl.offset) || std::abs(pl.normal.norm() - 1.0) > 1e-9)
      throw Error(fname + " has a plane whose normal is not a finite unit vector");
    Vec3 newell = Vec3::Zero();
    for (size_t k = 0; k < loop.size(); ++k) {
      const Vec3& a = vertices[loop[k]];
      const Vec3& b = vertices[loop[(k + 1) % loop.size()]];
      newell += (a - vertices[loop[0]]).cross(b - vertices[loop[0]]);
      if (std::abs(pl.signed_distance(a)) > ltol)
        throw Error(fname + " is not planar: vertex " + std::to_string(loop[k]) + " is " +
                    str(pl.signed_distance(a)) + " m off its plane");
      const int ia = loop[k], ib = loop[(k + 1) % loop.size()];
      if (ia == ib) throw Error(fname + " repeats vertex " + std::to_string(ia));
      if (++edge_use[{ia, ib}] > 1)
        throw Error("polyhedron edge " + std::to_string(ia) + "->" + std::to_string(ib) +
                    " is used twice in the same direction (inconsistent face orientation)");
    }
    if (!(newell.dot(pl.normal) > 0.0))
      throw Error(fname + " has the wrong orientation (its loop is not counter-clockwise seen from outside)");
    for (int i = 0; i < nv; ++i)
      if (pl.signed_distance(vertices[i]) > ltol)
        throw Error("polyhedron is not convex: vertex " + std::to_string(i) + " lies " +
                    str(pl.signed_distance(vertices[i])) + " m outside the plane of face " + std::to_string(f));
  }
  for (const auto& [e, count] : edge_use)
    if (!edge_use.count({e.second, e.first}))
      throw Error("polyhedron surface is open: edge " + std::to_string(e.first) + "->" + std::to_string(e.second) +
                  " has no opposite edge");
  const MassProperties m = mass_properties(*this);
  if (!(m.volume > ltol * size * size)) throw Error("polyhedron has zero volume");
}

}  // namespace ice
