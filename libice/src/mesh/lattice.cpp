#include "mesh/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ice::mesh_detail {

namespace {

bool near(const Vec2& a, const Vec2& b, double tol) { return (a - b).norm() <= tol; }

// Drop vertices where two edges with the same label meet in a straight line
// (left behind when two parts split by a diagonal are merged).
void fuse_collinear(CellPolygon& p) {
  bool changed = true;
  while (changed && p.v.size() > 3) {
    changed = false;
    const size_t n = p.v.size();
    for (size_t k = 0; k < n; ++k) {
      const size_t prev = (k + n - 1) % n, next = (k + 1) % n;
      if (p.label[prev] != p.label[k]) continue;
      const Vec2 e0 = p.v[k] - p.v[prev], e1 = p.v[next] - p.v[k];
      if (std::abs(cross(e0, e1)) <= 1e-12 * e0.norm() * e1.norm() && e0.dot(e1) > 0) {
        p.v.erase(p.v.begin() + static_cast<long>(k));
        p.label.erase(p.label.begin() + static_cast<long>(k));
        changed = true;
        break;
      }
    }
  }
}

// Union of two parts of one cell across a shared diagonal edge.
bool union_across(const CellPolygon& a, const CellPolygon& b, double tol, CellPolygon& u) {
  const size_t na = a.v.size(), nb = b.v.size();
  for (size_t i = 0; i < na; ++i) {
    if (!label::is_diagonal(a.label[i])) continue;
    const Vec2 p0 = a.v[i], p1 = a.v[(i + 1) % na];
    for (size_t j = 0; j < nb; ++j) {
      if (b.label[j] != a.label[i]) continue;
      const Vec2 q0 = b.v[j], q1 = b.v[(j + 1) % nb];
      if (!near(p0, q1, tol) || !near(p1, q0, tol)) continue;
      u = CellPolygon();
      // a from p1 around to p0, then b strictly between q1 (= p0) and q0 (= p1).
      for (size_t k = 0; k < na; ++k) {
        const size_t m = (i + 1 + k) % na;
        u.v.push_back(a.v[m]);
        u.label.push_back(m == i ? b.label[(j + 1) % nb] : a.label[m]);
      }
      for (size_t k = 1; k + 1 < nb; ++k) {
        const size_t m = (j + 1 + k) % nb;
        u.v.push_back(b.v[m]);
        u.label.push_back(b.label[m]);
      }
      fuse_collinear(u);
      return true;
    }
  }
  return false;
}

bool try_merge(CellPolygon& a, const CellPolygon& b, double tol) {
  CellPolygon u;
  if (!union_across(a, b, tol, u) || !is_convex_ccw(u.v, 1e-12)) return false;
  a = std::move(u);
  return true;
}

// A cell around one reflex vertex r of the outline cannot be convex: cut it
// in two through r. The cut may run in any direction between the
// extensions of the two outline edges at r (both halves are then convex);
// of eight directions spread over that range, take the one whose smaller
// half is largest, so that no sliver is left.
bool recut(const CellPolygon& u, int cut_label, CellPolygon& h1, CellPolygon& h2) {
  const size_t n = u.v.size();
  int reflex = -1;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 e0 = u.v[k] - u.v[(k + n - 1) % n], e1 = u.v[(k + 1) % n] - u.v[k];
    if (cross(e0, e1) < -1e-9 * e0.norm() * e1.norm()) {
      if (reflex >= 0) return false;  // more than one: leave the parts as they are
      reflex = static_cast<int>(k);
    }
  }
  if (reflex < 0) return false;
  const Vec2 r = u.v[static_cast<size_t>(reflex)];
  const Vec2 d1 = (r - u.v[(static_cast<size_t>(reflex) + n - 1) % n]).normalized();
  const Vec2 d2 = (r - u.v[(static_cast<size_t>(reflex) + 1) % n]).normalized();
  const double sweep = std::atan2(cross(d1, d2), d1.dot(d2));
  if (!(sweep > 0)) return false;
  const double base = std::atan2(d1.y(), d1.x());
  const double total = signed_area(u.v);
  double best = 0.0;
  for (int j = 0; j < 8; ++j) {
    const double phi = base + sweep * (j + 0.5) / 8.0;
    const Vec2 far = r + Vec2(std::cos(phi), std::sin(phi));
    const ClipLine left = ClipLine::through(r, far, cut_label, true);
    const ClipLine right = ClipLine::through(r, far, cut_label, false);
    CellPolygon a = clip(u, left), b = clip(u, right);
    if (a.empty() || b.empty() || !is_convex_ccw(a.v, 1e-12) || !is_convex_ccw(b.v, 1e-12)) continue;
    const double aa = signed_area(a.v), ab = signed_area(b.v);
    if (std::abs(aa + ab - total) > 1e-9 * total) continue;
    if (std::min(aa, ab) > best) {
      best = std::min(aa, ab);
      h1 = std::move(a);
      h2 = std::move(b);
    }
  }
  return best > 0;
}

struct HalfEdge {
  int kind;   // 0 Voronoi edge between generators g0 < g1; 1 diagonal inside generator g0
  int g0, g1; // key
  int element;
  Vec2 p, q;
};

}  // namespace

Lattice build_lattice(std::vector<std::vector<CellPolygon>> parts, double min_edge, int hole_count) {
  // Parts of one cell meet on a diagonal at points computed by different
  // clipping sequences: equal to rounding, far below any edge length.
  const double tol = 1e-3 * min_edge;
  Lattice out;
  // 1. Merge each generator's parts where the union stays convex.
  std::vector<CellPolygon> elements;
  for (size_t g = 0; g < parts.size(); ++g) {
    auto& ps = parts[g];
    bool merged = true;
    while (merged && ps.size() > 1) {
      merged = false;
      for (size_t i = 0; i < ps.size() && !merged; ++i)
        for (size_t j = i + 1; j < ps.size() && !merged; ++j)
          if (try_merge(ps[i], ps[j], tol)) {
            ps.erase(ps.begin() + static_cast<long>(j));
            merged = true;
          }
    }
    // Parts left unmerged meet at a reflex vertex: re-cut them there in the
    // best direction instead of along the arbitrary partition diagonal.
    for (size_t i = 0; i < ps.size(); ++i)
      for (size_t j = i + 1; j < ps.size(); ++j) {
        CellPolygon u, h1, h2;
        if (!union_across(ps[i], ps[j], tol, u)) continue;
        if (!recut(u, label::diagonal(1000000 + static_cast<int>(g)), h1, h2)) continue;
        if (std::min(signed_area(h1.v), signed_area(h2.v)) <= std::min(signed_area(ps[i].v), signed_area(ps[j].v)))
          continue;
        ps[i] = std::move(h1);
        ps[j] = std::move(h2);
      }
    for (auto& p : ps) {
      out.cell_generator.push_back(static_cast<int>(g));
      elements.push_back(std::move(p));
    }
  }
  const int n = static_cast<int>(elements.size());

  // 2. Half-edges keyed by what lies across them; boundary flags; holes.
  std::vector<HalfEdge> half;
  out.on_boundary.assign(static_cast<size_t>(n), 0);
  std::vector<std::vector<std::array<Vec2, 2>>> chords(static_cast<size_t>(hole_count));
  for (int e = 0; e < n; ++e) {
    const auto& poly = elements[static_cast<size_t>(e)];
    const int g = out.cell_generator[static_cast<size_t>(e)];
    const size_t m = poly.v.size();
    for (size_t k = 0; k < m; ++k) {
      const int lab = poly.label[k];
      const Vec2 p = poly.v[k], q = poly.v[(k + 1) % m];
      if (label::is_boundary(lab)) {
        if ((q - p).norm() > 0) out.on_boundary[static_cast<size_t>(e)] = 1;
        if (label::is_hole(lab)) chords[static_cast<size_t>(label::hole_index(lab))].push_back({p, q});
      } else if (lab >= 0) {
        half.push_back({0, std::min(g, lab), std::max(g, lab), e, p, q});
      } else if (label::is_diagonal(lab)) {
        half.push_back({1, g, lab, e, p, q});
      }
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& a, const HalfEdge& b) {
    return std::tie(a.kind, a.g0, a.g1, a.element) < std::tie(b.kind, b.g0, b.g1, b.element);
  });

  // 3. Match half-edges with the same key whose segments overlap.
  struct Shared {
    int a, b;
    Vec2 p, q;
  };
  std::vector<Shared> shared;
  for (size_t s = 0; s < half.size();) {
    size_t t = s;
    while (t < half.size() && half[t].kind == half[s].kind && half[t].g0 == half[s].g0 && half[t].g1 == half[s].g1) ++t;
    for (size_t i = s; i < t; ++i)
      for (size_t j = i + 1; j < t; ++j) {
        const HalfEdge &x = half[i], &y = half[j];
        if (x.element == y.element) continue;
        const int gx = out.cell_generator[static_cast<size_t>(x.element)];
        const int gy = out.cell_generator[static_cast<size_t>(y.element)];
        if (x.kind == 0 && gx == gy) continue;  // both on the same side
        const Vec2 d = x.q - x.p;
        const double len = d.norm();
        if (len == 0) continue;
        const Vec2 u = d / len;
        // Must be collinear (same bisector); project y onto x.
        if (std::abs(cross(u, y.p - x.p)) > 1e-9 * len + tol || std::abs(cross(u, y.q - x.p)) > 1e-9 * len + tol)
          continue;
        const double t0 = u.dot(y.p - x.p), t1 = u.dot(y.q - x.p);
        const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(len, std::max(t0, t1));
        if (hi - lo <= min_edge) continue;
        const Vec2 p = lo <= tol ? x.p : Vec2(x.p + lo * u);
        const Vec2 q = hi >= len - tol ? x.q : Vec2(x.p + hi * u);
        const int a = std::min(x.element, y.element), b = std::max(x.element, y.element);
        shared.push_back({a, b, x.element == a ? p : q, x.element == a ? q : p});
      }
    s = t;
  }
  // One beam per element pair; collinear pieces of one shared edge are joined.
  std::sort(shared.begin(), shared.end(), [](const Shared& x, const Shared& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  for (size_t s = 0; s < shared.size();) {
    size_t t = s;
    Vec2 p = shared[s].p, q = shared[s].q;
    while (t < shared.size() && shared[t].a == shared[s].a && shared[t].b == shared[s].b) ++t;
    if (t - s > 1) {
      const Vec2 u = (q - p).normalized();
      double lo = 0, hi = (q - p).norm();
      Vec2 plo = p, phi = q;
      for (size_t k = s + 1; k < t; ++k)
        for (const Vec2& r : {shared[k].p, shared[k].q}) {
          const double tt = u.dot(r - p);
          if (tt < lo) lo = tt, plo = r;
          if (tt > hi) hi = tt, phi = r;
        }
      p = plo, q = phi;
    }
    out.beam_cells.push_back({shared[s].a, shared[s].b});
    out.beam_edges.push_back({p, q});
    s = t;
  }

  // 4. Holes as meshed: the chord end points in order around the hole.
  out.holes.resize(static_cast<size_t>(hole_count));
  for (int j = 0; j < hole_count; ++j) {
    std::vector<Vec2> pts;
    for (const auto& c : chords[static_cast<size_t>(j)]) pts.push_back(c[0]), pts.push_back(c[1]);
    if (pts.empty()) continue;
    Vec2 centre = Vec2::Zero();
    for (const auto& p : pts) centre += p;
    centre /= static_cast<double>(pts.size());
    std::sort(pts.begin(), pts.end(), [&](const Vec2& a, const Vec2& b) {
      const double aa = std::atan2(a.y() - centre.y(), a.x() - centre.x());
      const double ab = std::atan2(b.y() - centre.y(), b.x() - centre.x());
      return aa > ab || (aa == ab && lex_less(a, b));  // clockwise
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
    out.holes[static_cast<size_t>(j)] = pts;
  }

  out.cells.reserve(elements.size());
  for (auto& e : elements) out.cells.push_back(std::move(e.v));
  return out;
}

}  // namespace ice::mesh_detail
