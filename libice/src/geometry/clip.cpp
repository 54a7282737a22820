// Half-space clipping: the clipped polyhedron with topology (clip), and the
// buoyancy fast path that returns only volume, centroid and section area
// (clipped_volume).
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "geometry/polygon.hpp"
#include "ice/geometry.hpp"

namespace ice {

namespace {

// Signed distances d[0..nv) of p's vertices to the plane of a half-space
// cut, those within 1e-12 of the position scale snapped to 0 (so no sliver
// faces or near-duplicate vertices are made), and which sides occur.
struct CutSides {
  bool any_in = false, any_out = false;
};
CutSides cut_distances(const ConvexPolyhedron& p, const Plane& h, double* d) {
  double scale = std::abs(h.offset);
  for (const Vec3& v : p.vertices) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * scale;
  CutSides s;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    d[i] = h.signed_distance(p.vertices[i]);
    if (std::abs(d[i]) <= eps) d[i] = 0.0;
    s.any_in |= d[i] < 0.0;
    s.any_out |= d[i] > 0.0;
  }
  return s;
}

}  // namespace

ConvexPolyhedron clip(const ConvexPolyhedron& p, const Plane& h) {
  const int nv = static_cast<int>(p.vertices.size());
  if (nv == 0) return {};
  std::vector<double> d(nv);
  const CutSides sides = cut_distances(p, h, d.data());
  if (!sides.any_out) return p;
  if (!sides.any_in) return {};

  ConvexPolyhedron out;
  std::vector<int> remap(nv, -1);
  std::vector<char> on_cut;  // per output vertex: lies on the cutting plane
  for (int i = 0; i < nv; ++i)
    if (d[i] <= 0.0) {
      remap[i] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(p.vertices[i]);
      on_cut.push_back(d[i] == 0.0);
    }
  std::map<std::pair<int, int>, int> edge_point;
  auto crossing = [&](int i, int j) {
    const std::pair<int, int> key{std::min(i, j), std::max(i, j)};
    auto it = edge_point.find(key);
    if (it != edge_point.end()) return it->second;
    // Interpolate from the lower index so both faces sharing the edge get
    // the identical point.
    const int a = key.first, b = key.second;
    const double t = d[a] / (d[a] - d[b]);
    const int idx = static_cast<int>(out.vertices.size());
    out.vertices.push_back(p.vertices[a] + t * (p.vertices[b] - p.vertices[a]));
    on_cut.push_back(1);
    edge_point.emplace(key, idx);
    return idx;
  };
  for (size_t f = 0; f < p.faces.size(); ++f) {
    const auto& loop = p.faces[f];
    std::vector<int> kept;
    const int n = static_cast<int>(loop.size());
    for (int k = 0; k < n; ++k) {
      const int i = loop[k], j = loop[(k + 1) % n];
      if (d[i] <= 0.0) kept.push_back(remap[i]);
      if ((d[i] < 0.0 && d[j] > 0.0) || (d[i] > 0.0 && d[j] < 0.0)) kept.push_back(crossing(i, j));
    }
    if (kept.size() >= 3) {
      out.faces.push_back(std::move(kept));
      out.planes.push_back(p.planes[f]);
    }
  }
  // The cut face: every output vertex on the plane, ordered by angle about
  // their mean, counter-clockwise seen along the outward normal h.normal.
  std::vector<int> cut;
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < static_cast<int>(out.vertices.size()); ++i)
    if (on_cut[i]) {
      cut.push_back(i);
      c += out.vertices[i];
    }
  if (cut.size() >= 3) {
    c /= static_cast<double>(cut.size());
    const Vec3 n = h.normal;
    const Vec3 u = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 w = n.cross(u);
    std::vector<std::pair<double, int>> by_angle;
    for (int i : cut) {
      const Vec3 r = out.vertices[i] - c;
      by_angle.emplace_back(std::atan2(r.dot(w), r.dot(u)), i);
    }
    std::sort(by_angle.begin(), by_angle.end());
    std::vector<int> loop;
    for (const auto& [angle, i] : by_angle) loop.push_back(i);
    out.faces.push_back(std::move(loop));
    out.planes.push_back(h);
  }
  // Drop vertices no face uses (possible only through snapping).
  std::vector<int> used(out.vertices.size(), -1);
  std::vector<Vec3> verts;
  for (auto& loop : out.faces)
    for (int& v : loop) {
      if (used[v] < 0) {
        used[v] = static_cast<int>(verts.size());
        verts.push_back(out.vertices[v]);
      }
      v = used[v];
    }
  out.vertices = std::move(verts);
  if (out.faces.size() < 4) return {};
  return out;
}

ClippedVolume clipped_volume(const ConvexPolyhedron& p, const Plane& h) {
  ClippedVolume r;
  const int nv = static_cast<int>(p.vertices.size());
  if (nv == 0) return r;
  double stack_d[detail::PolygonScratch::kInline];
  std::vector<double> heap_d;
  double* d = stack_d;
  if (nv > detail::PolygonScratch::kInline) {
    heap_d.resize(nv);
    d = heap_d.data();
  }
  double dmin = INFINITY, dmax = -INFINITY;
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < nv; ++i) {
    d[i] = h.signed_distance(p.vertices[i]);
    dmin = std::min(dmin, d[i]);
    dmax = std::max(dmax, d[i]);
    mean += p.vertices[i];
  }
  mean /= static_cast<double>(nv);
  if (dmin >= 0.0) return r;  // wholly outside (dry)

  detail::PolygonScratch scratch;
  detail::VolumeSums sums;
  if (dmax <= 0.0) {  // wholly inside: the body's own volume and centroid
    for (size_t f = 0; f < p.faces.size(); ++f) {
      const auto& loop = p.faces[f];
      const int n = static_cast<int>(loop.size());
      Vec3* poly = scratch.points(0, n);
      for (int k = 0; k < n; ++k) poly[k] = p.vertices[loop[k]];
      const Plane& pl = p.planes[f];
      sums.add(detail::face_sums(poly, n, pl.normal, mean), pl.offset - pl.normal.dot(mean));
    }
    if (sums.volume > 0.0) {
      r.volume = sums.volume;
      r.centroid = mean + sums.moment / sums.volume;
    }
    return r;
  }
  // Cut: the reference point o lies on the cutting plane, so the cut face
  // adds nothing to the volume or moment sums and is never built; its area
  // follows from the closed surface: sum of area vectors = 0.
  const Vec3 o = mean - h.signed_distance(mean) * h.normal;
  Vec3 area_vector = Vec3::Zero();
  for (size_t f = 0; f < p.faces.size(); ++f) {
    const auto& loop = p.faces[f];
    const int n = static_cast<int>(loop.size());
    double fmin = INFINITY, fmax = -INFINITY;
    for (int k = 0; k < n; ++k) {
      fmin = std::min(fmin, d[loop[k]]);
      fmax = std::max(fmax, d[loop[k]]);
    }
    if (fmin >= 0.0) continue;
    Vec3* poly = scratch.points(0, n);
    for (int k = 0; k < n; ++k) poly[k] = p.vertices[loop[k]];
    int m = n;
    if (fmax > 0.0) {
      double* fd = scratch.distances(n);
      for (int k = 0; k < n; ++k) fd[k] = d[loop[k]];
      Vec3* out = scratch.points(1, 2 * n);
      m = detail::clip_polygon(poly, fd, n, out);
      poly = out;
    }
    const Plane& pl = p.planes[f];
    const detail::FaceSums fs = detail::face_sums(poly, m, pl.normal, o);
    sums.add(fs, pl.offset - pl.normal.dot(o));
    area_vector += fs.area * pl.normal;
  }
  if (!(sums.volume > 0.0)) return r;
  r.volume = sums.volume;
  r.centroid = o + sums.moment / sums.volume;
  r.cut_area = std::max(0.0, -h.normal.dot(area_vector));
  return r;
}

}  // namespace ice
