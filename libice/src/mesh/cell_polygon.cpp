#include "mesh/cell_polygon.hpp"

#include <cmath>

namespace ice::mesh_detail {

ClipLine ClipLine::through(const Vec2& from, const Vec2& to, int label_, bool keep_left_of_from_to) {
  ClipLine l;
  l.label = label_;
  if (lex_less(from, to)) {
    l.a = from, l.b = to, l.keep_left = keep_left_of_from_to;
  } else {
    l.a = to, l.b = from, l.keep_left = !keep_left_of_from_to;
  }
  return l;
}

Vec2 intersect(const ClipLine& line, const Vec2& p, const Vec2& q) {
  const Vec2& s = lex_less(p, q) ? p : q;
  const Vec2& e = lex_less(p, q) ? q : p;
  const double ds = line.raw(s), de = line.raw(e);
  const double t = ds / (ds - de);
  return s + t * (e - s);
}

CellPolygon clip(const CellPolygon& poly, const ClipLine& line) {
  CellPolygon out;
  const size_t n = poly.v.size();
  if (n < 3) return out;
  out.v.reserve(n + 2);
  out.label.reserve(n + 2);
  std::vector<double> s(n);
  bool all_in = true, all_out = true;
  for (size_t k = 0; k < n; ++k) {
    s[k] = line.side(poly.v[k]);
    if (s[k] < 0) all_in = false;
    else all_out = false;
  }
  if (all_in) return poly;
  if (all_out) return out;
  for (size_t k = 0; k < n; ++k) {
    const size_t m = (k + 1) % n;
    const bool in_p = s[k] >= 0, in_q = s[m] >= 0;
    if (in_p) {
      out.v.push_back(poly.v[k]);
      out.label.push_back(poly.label[k]);
      if (!in_q) {
        out.v.push_back(intersect(line, poly.v[k], poly.v[m]));
        out.label.push_back(line.label);
      }
    } else if (in_q) {
      out.v.push_back(intersect(line, poly.v[k], poly.v[m]));
      out.label.push_back(poly.label[k]);
    }
  }
  remove_duplicate_vertices(out);
  return out;
}

void remove_duplicate_vertices(CellPolygon& poly) {
  // Drop zero-length edges (vertex equal to the next one); the edge after
  // keeps its label.
  bool changed = true;
  while (changed && poly.v.size() >= 2) {
    changed = false;
    const size_t n = poly.v.size();
    for (size_t k = 0; k < n; ++k) {
      if (poly.v[k] == poly.v[(k + 1) % n]) {
        poly.v.erase(poly.v.begin() + static_cast<long>(k));
        poly.label.erase(poly.label.begin() + static_cast<long>(k));
        changed = true;
        break;
      }
    }
  }
  if (poly.v.size() < 3) {
    poly.v.clear();
    poly.label.clear();
  }
}

AreaMoment area_moment(const std::vector<Vec2>& v) {
  // Shoelace about the first vertex (better conditioned far from the origin).
  AreaMoment m;
  const size_t n = v.size();
  if (n < 3) return m;
  const Vec2 o = v[0];
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  for (size_t k = 1; k + 1 < n; ++k) {
    const Vec2 p = v[k] - o, q = v[k + 1] - o;
    const double c = cross(p, q);
    a2 += c;
    cx += c * (p.x() + q.x());
    cy += c * (p.y() + q.y());
  }
  m.area = 0.5 * a2;
  m.first = m.area * o + Vec2(cx, cy) / 6.0;
  return m;
}

double signed_area(const std::vector<Vec2>& v) { return area_moment(v).area; }

Vec2 centroid(const std::vector<Vec2>& v) {
  const AreaMoment m = area_moment(v);
  if (std::abs(m.area) > 0) return m.first / m.area;
  Vec2 c = Vec2::Zero();
  for (const auto& p : v) c += p;
  return v.empty() ? c : Vec2(c / static_cast<double>(v.size()));
}

bool is_convex_ccw(const std::vector<Vec2>& v, double rel_tol) {
  const size_t n = v.size();
  if (n < 3) return false;
  const Box b = box_of(v);
  const double scale = (b.hi - b.lo).norm();
  if (!(scale > 0)) return false;
  if (signed_area(v) <= 0) return false;
  for (size_t k = 0; k < n; ++k) {
    const Vec2& p = v[(k + n - 1) % n];
    const Vec2& q = v[k];
    const Vec2& r = v[(k + 1) % n];
    // Signed distance of q from the chord p-r must not point outward.
    const Vec2 d = r - p;
    const double len = d.norm();
    if (len == 0) continue;
    if (cross(d, q - p) / len > rel_tol * scale) return false;  // q bulges inward (reflex)
  }
  // Total turning must be one turn (rules out star-like self overlap).
  double turn = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 e0 = v[(k + 1) % n] - v[k], e1 = v[(k + 2) % n] - v[(k + 1) % n];
    turn += std::atan2(cross(e0, e1), e0.dot(e1));
  }
  return std::abs(turn - 2 * pi) < 1e-6;
}

Box box_of(const std::vector<Vec2>& v) {
  Box b;
  for (const auto& p : v) b.add(p);
  return b;
}

}  // namespace ice::mesh_detail
