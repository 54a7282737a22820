// Intersection of two convex polyhedra reduced to what the contact model
// needs (volume, centroid, area vector on A). The surface of A n B is made of
// the faces of A clipped by B's planes and the faces of B clipped by A's
// planes; volume and centroid follow from the divergence theorem over these
// polygons, so no topology is ever built and nothing is allocated for
// polyhedra up to kMax vertices and faces. See docs/theory.md, Geometry.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/polygon.hpp"
#include "ice/geometry.hpp"

namespace ice {

namespace {

// Stack workspace limits: faces per body and entries per distance table.
constexpr int kMax = 64;
constexpr size_t kMaxEntries = 2048;

// Relative tolerances of the coplanar-face rule: faces whose planes agree in
// direction to kParallel (sine of the angle) and whose vertices lie within
// kCoplanar x (size + position scale) of the other plane are one plane.
constexpr double kParallel = 1e-9;
constexpr double kCoplanar = 1e-12;

enum : int8_t { kNone = 0, kSame = 1, kOpposite = -1 };

struct Workspace {
  double* d_ab;   // distances of A's vertices to B's planes, [plane of B][vertex of A]
  double* d_ba;   // distances of B's vertices to A's planes, [plane of A][vertex of B]
  int8_t* pair;   // coplanar rule per (face of A, face of B)
  int* cuts;      // scratch list of cutting planes for one face
};

bool separated_by_planes(const ConvexPolyhedron& p, const ConvexPolyhedron& q) {
  // True when all of q's vertices lie on or outside one of p's planes.
  for (const Plane& pl : p.planes) {
    bool all_out = true;
    for (const Vec3& v : q.vertices)
      if (pl.signed_distance(v) < 0.0) {
        all_out = false;
        break;
      }
    if (all_out) return true;
  }
  return false;
}

void fill_distances(const ConvexPolyhedron& p, const ConvexPolyhedron& q, double* d) {
  // d[j * nq + v] = distance of q's vertex v to p's plane j.
  const size_t nq = q.vertices.size();
  for (size_t j = 0; j < p.planes.size(); ++j) {
    const Vec3 n = p.planes[j].normal;
    const double off = p.planes[j].offset;
    double* row = d + j * nq;
    for (size_t v = 0; v < nq; ++v) row[v] = n.dot(q.vertices[v]) - off;
  }
}

double max_abs_on_face(const std::vector<int>& loop, const double* row) {
  double m = 0.0;
  for (int v : loop) m = std::max(m, std::abs(row[v]));
  return m;
}

// Clips every face of p by the planes of q that cut it and adds the pieces
// to the sums. d_pq: distances of p's vertices to q's planes. When
// p_is_a, the pieces also make S_A and coplanar-same planes of q are not
// applied; otherwise faces of p in a coplanar-same pair are dropped (they
// are counted on A).
void add_clipped_faces(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const double* d_pq,
                       const int8_t* pair, bool p_is_a, int* cuts, const Vec3& o,
                       detail::PolygonScratch& scratch, detail::VolumeSums& sums, Vec3& area_vector) {
  const int np = static_cast<int>(p.vertices.size());
  const int nfp = static_cast<int>(p.faces.size());
  const int nfq = static_cast<int>(q.planes.size());
  for (int f = 0; f < nfp; ++f) {
    const auto& loop = p.faces[f];
    const int n = static_cast<int>(loop.size());
    int ncut = 0;
    bool gone = false;
    for (int j = 0; j < nfq; ++j) {
      const int8_t rule = p_is_a ? pair[f * nfq + j] : pair[j * nfp + f];
      if (rule == kSame) {
        if (p_is_a) continue;
        gone = true;
        break;
      }
      const double* row = d_pq + static_cast<size_t>(j) * np;
      double mn = INFINITY, mx = -INFINITY;
      for (int v : loop) {
        mn = std::min(mn, row[v]);
        mx = std::max(mx, row[v]);
      }
      if (mn >= 0.0) {  // wholly outside (or on) this plane
        gone = true;
        break;
      }
      if (mx > 0.0) cuts[ncut++] = j;
    }
    if (gone) continue;

    Vec3* poly = scratch.points(0, n);
    for (int k = 0; k < n; ++k) poly[k] = p.vertices[loop[k]];
    int m = n, which = 0;
    for (int c = 0; c < ncut && m >= 3; ++c) {
      const Plane& pl = q.planes[cuts[c]];
      double* d = scratch.distances(m);
      if (c == 0) {
        const double* row = d_pq + static_cast<size_t>(cuts[0]) * np;
        for (int k = 0; k < n; ++k) d[k] = row[loop[k]];
      } else {
        for (int k = 0; k < m; ++k) d[k] = pl.signed_distance(poly[k]);
      }
      Vec3* out = scratch.points(1 - which, 2 * m);
      m = detail::clip_polygon(poly, d, m, out);
      poly = out;
      which = 1 - which;
    }
    if (m < 3) continue;
    const Plane& own = p.planes[f];
    const detail::FaceSums fs = detail::face_sums(poly, m, own.normal, o);
    sums.add(fs, own.offset - own.normal.dot(o));
    if (p_is_a) area_vector += fs.area * own.normal;
  }
}

Overlap intersect_with(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const BoundingSphere& sa,
                       const BoundingSphere& sb, Workspace& w) {
  const int nva = static_cast<int>(a.vertices.size()), nvb = static_cast<int>(b.vertices.size());
  const int nfa = static_cast<int>(a.faces.size()), nfb = static_cast<int>(b.faces.size());
  fill_distances(b, a, w.d_ab);
  fill_distances(a, b, w.d_ba);

  // Coplanar face pairs, decided once per pair so that both sides agree.
  const double scale = sa.radius + sb.radius + sa.center.cwiseAbs().maxCoeff() + sb.center.cwiseAbs().maxCoeff();
  const double eps = kCoplanar * scale;
  for (int i = 0; i < nfa; ++i) {
    const Vec3& ni = a.planes[i].normal;
    for (int j = 0; j < nfb; ++j) {
      int8_t rule = kNone;
      const Vec3& nj = b.planes[j].normal;
      const double c = ni.dot(nj);
      if (std::abs(c) > 0.5 && ni.cross(nj).squaredNorm() <= kParallel * kParallel) {
        const bool near = max_abs_on_face(a.faces[i], w.d_ab + static_cast<size_t>(j) * nva) <= eps ||
                          max_abs_on_face(b.faces[j], w.d_ba + static_cast<size_t>(i) * nvb) <= eps;
        if (near) {
          if (c < 0.0) return {};  // touching face to face: A n B lies in the plane
          rule = kSame;
        }
      }
      w.pair[i * nfb + j] = rule;
    }
  }

  const Vec3 o = 0.5 * (sa.center + sb.center);
  detail::PolygonScratch scratch;
  detail::VolumeSums sums;
  Vec3 area_vector = Vec3::Zero();
  add_clipped_faces(a, b, w.d_ab, w.pair, true, w.cuts, o, scratch, sums, area_vector);
  add_clipped_faces(b, a, w.d_ba, w.pair, false, w.cuts, o, scratch, sums, area_vector);

  Overlap r;
  if (!(sums.volume > 0.0) || !std::isfinite(sums.volume)) return r;
  r.volume = sums.volume;
  r.centroid = o + sums.moment / sums.volume;
  r.area_vector_a = area_vector;
  r.area = area_vector.norm();
  return r;
}

}  // namespace

Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  if (a.vertices.empty() || b.vertices.empty() || a.faces.empty() || b.faces.empty()) return {};
  const BoundingSphere sa = bounding_sphere(a), sb = bounding_sphere(b);
  const double reach = sa.radius + sb.radius;
  if ((sa.center - sb.center).squaredNorm() > reach * reach) return {};
  if (separated_by_planes(a, b) || separated_by_planes(b, a)) return {};

  const size_t nva = a.vertices.size(), nvb = b.vertices.size();
  const size_t nfa = a.faces.size(), nfb = b.faces.size();
  Workspace w;
  if (nfa <= kMax && nfb <= kMax && nfb * nva <= kMaxEntries && nfa * nvb <= kMaxEntries) {
    double d_ab[kMaxEntries], d_ba[kMaxEntries];
    int8_t pair[kMax * kMax];
    int cuts[kMax];
    w = {d_ab, d_ba, pair, cuts};
    return intersect_with(a, b, sa, sb, w);
  }
  std::vector<double> d_ab(nfb * nva), d_ba(nfa * nvb);
  std::vector<int8_t> pair(nfa * nfb);
  std::vector<int> cuts(std::max(nfa, nfb));
  w = {d_ab.data(), d_ba.data(), pair.data(), cuts.data()};
  return intersect_with(a, b, sa, sb, w);
}

}  // namespace ice
