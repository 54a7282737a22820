// Convex plan polygons whose edges remember what made them (a neighbouring
// generator, the outline, a hole, or an internal diagonal of the outline's
// convex decomposition), and half-plane clipping that keeps those labels.
// Private to ice_mesh.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "ice/types.hpp"

namespace ice::mesh_detail {

// A number for an error message, shortest readable form (0.045, not 0.045000).
inline std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Edge labels: >= 0 is the generator on the other side of a Voronoi edge.
namespace label {
inline constexpr int outline = -1;
inline constexpr int unknown = -2;            // far dummy generators
inline int hole(int j) { return -10 - j; }    // j < 1000
inline bool is_hole(int l) { return l <= -10 && l > -1010; }
inline int hole_index(int l) { return -10 - l; }
inline int diagonal(int d) { return -100000 - d; }
inline bool is_diagonal(int l) { return l <= -100000; }
inline bool is_boundary(int l) { return l == outline || is_hole(l); }
}  // namespace label

struct CellPolygon {
  std::vector<Vec2> v;     // counter-clockwise
  std::vector<int> label;  // label[k]: edge v[k] -> v[k+1]
  bool empty() const { return v.size() < 3; }
};

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline bool lex_less(const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }

// The half-plane on one side of the line through a and b. The line is stored
// with its end points in lexicographic order so that two cells clipped by the
// same line from opposite sides compute bit-identical intersection points.
struct ClipLine {
  Vec2 a, b;
  bool keep_left = true;  // keep the side left of a -> b
  int label = label::outline;

  static ClipLine through(const Vec2& from, const Vec2& to, int label_, bool keep_left_of_from_to = true);
  double side(const Vec2& p) const {  // > 0 inside
    const double s = cross(b - a, p - a);
    return keep_left ? s : -s;
  }
  double raw(const Vec2& p) const { return cross(b - a, p - a); }
};

// Intersection of segment p-q with the line, computed from the segment's end
// points in lexicographic order (bit-identical for either direction).
Vec2 intersect(const ClipLine& line, const Vec2& p, const Vec2& q);

CellPolygon clip(const CellPolygon& poly, const ClipLine& line);
void remove_duplicate_vertices(CellPolygon& poly);

double signed_area(const std::vector<Vec2>& v);
Vec2 centroid(const std::vector<Vec2>& v);  // area centroid (vertex mean if degenerate)
struct AreaMoment {
  double area = 0.0;
  Vec2 first = Vec2::Zero();  // integral of x over the polygon
};
AreaMoment area_moment(const std::vector<Vec2>& v);

// Convex within a tolerance relative to the polygon's size (collinear allowed).
bool is_convex_ccw(const std::vector<Vec2>& v, double rel_tol = 1e-9);

struct Box {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  void add(const Vec2& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  bool overlaps(const Box& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};
Box box_of(const std::vector<Vec2>& v);

}  // namespace ice::mesh_detail
