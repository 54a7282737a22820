// Convex hull of a small point set: incremental hull of triangles with a
// length tolerance, then triangles that share a plane are merged into one
// polygonal face whose vertex loop is the 2D hull of its points (interior
// and collinear points dropped). O(n^2) in the number of points, meant for
// element-sized inputs (tens of points).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "ice/geometry.hpp"

namespace ice {

namespace {

struct Tri {
  std::array<int, 3> v;
  Vec3 n;
  double off;
  bool alive = true;
};

Tri make_tri(std::span<const Vec3> pts, int a, int b, int c) {
  Tri t;
  t.v = {a, b, c};
  const Vec3 n = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
  const double len = n.norm();
  t.n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  t.off = t.n.dot(pts[a]);
  return t;
}

// 2D convex hull (Andrew's monotone chain), counter-clockwise, points
// within tol of a hull edge's line dropped. Returns indices into xy.
std::vector<int> hull_2d(const std::vector<Vec2>& xy, double tol) {
  const int n = static_cast<int>(xy.size());
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return xy[a].x() < xy[b].x() || (xy[a].x() == xy[b].x() && xy[a].y() < xy[b].y());
  });
  auto left_of = [&](int o, int a, int b) {  // b strictly left of o->a by more than tol
    const Vec2 e = xy[a] - xy[o];
    const double len = e.norm();
    if (len == 0.0) return false;
    return (e.x() * (xy[b].y() - xy[o].y()) - e.y() * (xy[b].x() - xy[o].x())) / len > tol;
  };
  std::vector<int> h(2 * n);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && !left_of(h[k - 2], h[k - 1], idx[i])) --k;
    h[k++] = idx[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && !left_of(h[k - 2], h[k - 1], idx[i])) --k;
    h[k++] = idx[i];
  }
  h.resize(std::max(0, k - 1));
  return h;
}

}  // namespace

ConvexPolyhedron ConvexPolyhedron::from_points(std::span<const Vec3> pts) {
  const int n = static_cast<int>(pts.size());
  if (n < 4) throw Error("convex hull needs at least 4 points, got " + std::to_string(n));
  Vec3 lo = pts[0], hi = pts[0];
  for (int i = 0; i < n; ++i) {
    if (!pts[i].allFinite()) throw Error("convex hull: point " + std::to_string(i) + " is not finite");
    lo = lo.cwiseMin(pts[i]);
    hi = hi.cwiseMax(pts[i]);
  }
  const double size = (hi - lo).norm();
  const double tol = 1e-10 * std::max(size, hi.cwiseAbs().cwiseMax(lo.cwiseAbs()).maxCoeff());
  if (!(size > tol)) throw Error("convex hull is degenerate: all points coincide");

  // Initial tetrahedron from extreme points.
  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (pts[i].x() < pts[i0].x()) i0 = i;
  int i1 = -1;
  double best = -1.0;
  for (int i = 0; i < n; ++i) {
    const double d = (pts[i] - pts[i0]).squaredNorm();
    if (d > best) best = d, i1 = i;
  }
  const Vec3 axis = (pts[i1] - pts[i0]).normalized();
  int i2 = -1;
  best = -1.0;
  for (int i = 0; i < n; ++i) {
    const double d = (pts[i] - pts[i0]).cross(axis).norm();
    if (d > best) best = d, i2 = i;
  }
  if (!(best > tol)) throw Error("convex hull is degenerate: all points are collinear");
  const Vec3 pn = (pts[i1] - pts[i0]).cross(pts[i2] - pts[i0]).normalized();
  int i3 = -1;
  best = -1.0;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(pn.dot(pts[i] - pts[i0]));
    if (d > best) best = d, i3 = i;
  }
  if (!(best > tol)) throw Error("convex hull is degenerate: all points are coplanar (zero volume)");

  std::vector<Tri> tris;
  const Vec3 inner = 0.25 * (pts[i0] + pts[i1] + pts[i2] + pts[i3]);
  for (const auto& f : std::array<std::array<int, 3>, 4>{{{i0, i1, i2}, {i0, i1, i3}, {i0, i2, i3}, {i1, i2, i3}}}) {
    Tri t = make_tri(pts, f[0], f[1], f[2]);
    if (t.n.dot(inner) - t.off > 0.0) t = make_tri(pts, f[0], f[2], f[1]);
    tris.push_back(t);
  }

  std::vector<char> visible;
  std::vector<std::array<int, 2>> horizon;
  for (int p = 0; p < n; ++p) {
    if (p == i0 || p == i1 || p == i2 || p == i3) continue;
    visible.assign(tris.size(), 0);
    bool any = false;
    for (size_t t = 0; t < tris.size(); ++t)
      if (tris[t].alive && tris[t].n.dot(pts[p]) - tris[t].off > tol) visible[t] = 1, any = true;
    if (!any) continue;
    // Horizon: directed edges of visible triangles whose reverse belongs to
    // a live triangle that is not visible.
    horizon.clear();
    for (size_t t = 0; t < tris.size(); ++t) {
      if (!visible[t]) continue;
      for (int e = 0; e < 3; ++e) {
        const int a = tris[t].v[e], b = tris[t].v[(e + 1) % 3];
        for (size_t u = 0; u < tris.size(); ++u) {
          if (!tris[u].alive || visible[u]) continue;
          const auto& w = tris[u].v;
          if ((w[0] == b && w[1] == a) || (w[1] == b && w[2] == a) || (w[2] == b && w[0] == a)) {
            horizon.push_back({a, b});
            break;
          }
        }
      }
    }
    for (size_t t = 0; t < tris.size(); ++t)
      if (visible[t]) tris[t].alive = false;
    for (const auto& e : horizon) tris.push_back(make_tri(pts, e[0], e[1], p));
  }

  // Merge triangles into planar faces: breadth-first from each unassigned
  // triangle over edge neighbours whose vertices lie within tol of the seed
  // plane and whose normal agrees.
  std::vector<int> live;
  for (size_t t = 0; t < tris.size(); ++t)
    if (tris[t].alive) live.push_back(static_cast<int>(t));
  std::vector<int> group(tris.size(), -1);
  ConvexPolyhedron out;
  std::vector<int> vmap(n, -1);
  std::vector<std::vector<int>> face_points;
  std::vector<Vec3> face_normals;
  for (int seed : live) {
    if (group[seed] >= 0) continue;
    const int g = static_cast<int>(face_points.size());
    const Tri& s = tris[seed];
    std::vector<int> queue{seed};
    group[seed] = g;
    std::vector<int> members;
    for (size_t q = 0; q < queue.size(); ++q) {
      const Tri& t = tris[queue[q]];
      members.push_back(queue[q]);
      for (int e = 0; e < 3; ++e) {
        const int a = t.v[e], b = t.v[(e + 1) % 3];
        for (int u : live) {
          if (group[u] >= 0) continue;
          const auto& w = tris[u].v;
          if (!((w[0] == b && w[1] == a) || (w[1] == b && w[2] == a) || (w[2] == b && w[0] == a))) continue;
          bool flat = tris[u].n.dot(s.n) > 0.0;
          for (int k = 0; k < 3 && flat; ++k) flat = std::abs(s.n.dot(pts[w[k]]) - s.off) <= tol;
          if (flat) {
            group[u] = g;
            queue.push_back(u);
          }
        }
      }
    }
    std::vector<int> ids;
    for (int t : members)
      for (int v : tris[t].v) ids.push_back(v);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    face_points.push_back(ids);
    face_normals.push_back(s.n);
  }
  for (size_t f = 0; f < face_points.size(); ++f) {
    const Vec3 nrm = face_normals[f];
    const Vec3 u = (std::abs(nrm.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(nrm).normalized();
    const Vec3 w = nrm.cross(u);
    std::vector<Vec2> xy;
    for (int v : face_points[f]) xy.emplace_back(u.dot(pts[v]), w.dot(pts[v]));
    const std::vector<int> h = hull_2d(xy, tol);
    if (h.size() < 3) continue;  // sliver from rounding: its area is below tolerance
    std::vector<int> loop;
    for (int k : h) {
      const int v = face_points[f][k];
      if (vmap[v] < 0) {
        vmap[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(pts[v]);
      }
      loop.push_back(vmap[v]);
    }
    // Plane through the loop: Newell normal, mean offset.
    Vec3 newell = Vec3::Zero();
    const Vec3 c0 = out.vertices[loop[0]];
    for (size_t k = 1; k + 1 < loop.size(); ++k)
      newell += (out.vertices[loop[k]] - c0).cross(out.vertices[loop[k + 1]] - c0);
    const Vec3 normal = newell.normalized();
    double off = 0.0;
    for (int v : loop) off += normal.dot(out.vertices[v]);
    off /= static_cast<double>(loop.size());
    out.faces.push_back(std::move(loop));
    out.planes.push_back({normal, off});
  }
  if (out.faces.size() < 4) throw Error("convex hull is degenerate: fewer than 4 faces");
  return out;
}

}  // namespace ice
