// The crushed-only witness (geometry.hpp): a proof, checked with a few
// support evaluations, that a crushed pair overlaps only in crushed volume.
//
// Separation. For any lambda >= 0 and x in P n H (H: c.x <= e),
//   n.x <= n.x - lambda (c.x - e) = (n - lambda c).x + lambda e,
// so max over P n H of n.x <= max over P's vertices of (n - lambda c).x +
// lambda e: a bound from P's vertices alone, without clipping P. When it
// lies below min over Q's vertices of n.x, the plane normal to n between
// them separates P n H from Q. Directions tried: the cut's own normal
// (lambda = 1: Q wholly beyond the cut) and the inward normals of Q's faces,
// each with its best lambda.
#include <algorithm>
#include <cmath>

#include "geometry/pair_tolerance.hpp"
#include "ice/geometry.hpp"

namespace ice {

namespace {

// Clearance of the separation (relative to pair_scale, a thousand times the
// coplanar tolerance: far above rounding, and for ice blocks a few metres
// from the origin a few nanometres), and how far inside the other body the
// witness vertex must be: twice intersect's margin, so that intersect_cut
// sees it inside too.
constexpr double kClearance = 1e3 * detail::kCoplanar;
constexpr double kInside = 2.0 * detail::kInsideFactor * detail::kCoplanar;
// lambda is a multiplier of the cut plane's offset: bounded so that the
// bound's rounding stays small against the clearance.
constexpr double kMaxLambda = 1e3;

// The bound on max of n.x over P n H for this lambda.
double bound(const ConvexPolyhedron& p, const Plane& cut, const Vec3& n, double lambda) {
  return max_along(p, n - lambda * cut.normal) + lambda * cut.offset;
}

// The lambda in [0, kMaxLambda] that minimises max_v (a_v - lambda h_v),
// a_v = n.v and h_v = cut distance of P's vertex v: a convex piecewise-linear
// function, walked from lambda = 0 to the right along its active line until
// the active line no longer falls. (Any lambda >= 0 gives a valid bound:
// rounding here can only cost a witness, never make a wrong one.)
double best_lambda(const ConvexPolyhedron& p, const Plane& cut, const Vec3& n) {
  const int nv = static_cast<int>(p.vertices.size());
  double a[64], h[64];
  if (nv == 0 || nv > 64) return 0.0;  // (0: P's own support)
  for (int v = 0; v < nv; ++v) a[v] = n.dot(p.vertices[v]), h[v] = cut.signed_distance(p.vertices[v]);
  // the line active just right of 0: the largest value, ties to the least
  // fall (smallest h)
  int i = 0;
  for (int v = 1; v < nv; ++v)
    if (a[v] > a[i] || (a[v] == a[i] && h[v] < h[i])) i = v;
  double lambda = 0.0;
  while (h[i] > 0.0) {  // it falls: go right to the line that overtakes it
    int next = -1;
    double at = kMaxLambda;
    for (int v = 0; v < nv; ++v)
      if (h[v] < h[i]) {
        const double x = std::max(lambda, (a[i] - a[v]) / (h[i] - h[v]));
        if (x < at || (x == at && next >= 0 && h[v] < h[next])) at = x, next = v;
      }
    lambda = at;
    if (next < 0) break;  // nothing overtakes it before kMaxLambda
    i = next;             // (h[i] falls each time: at most nv turns)
  }
  return std::min(lambda, kMaxLambda);
}

// Clearance of the separation along n with this lambda (> 0: separated).
double gap(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut, const Vec3& n, double lambda) {
  return min_along(q, n) - bound(p, cut, n, lambda);
}

bool inside(const Vec3& x, const ConvexPolyhedron& body, double margin) {
  for (const Plane& pl : body.planes)
    if (!(pl.signed_distance(x) < -margin)) return false;
  return true;
}

// Pairs that intersect_cut takes through its fast path, past the cheap
// rejections (whole bodies, spheres within reach, as prepare): only there
// is its verdict on an empty cut overlap the one the witness proves.
bool kernel_would_clip(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const BoundingSphere& sp,
                       const BoundingSphere& sq) {
  if (p.vertices.empty() || q.vertices.empty() || p.faces.empty() || q.faces.empty()) return false;
  if (!detail::small_enough(p, q, 1) || !detail::small_enough(q, p, 1)) return false;
  const double reach = sp.radius + sq.radius;
  return (sp.center - sq.center).squaredNorm() <= reach * reach;
}

// The cut removes part of P but not all of it, by more than rounding.
bool cut_crosses(const ConvexPolyhedron& p, const Plane& cut, double margin) {
  bool kept = false, removed = false;
  for (const Vec3& v : p.vertices) {
    const double d = cut.signed_distance(v);
    kept |= d < -margin;
    removed |= d > margin;
  }
  return kept && removed;
}

bool vertex_inside(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const CrushedOnlyWitness& w, double margin) {
  const ConvexPolyhedron& of = w.vertex_of_p ? p : q;
  const ConvexPolyhedron& in = w.vertex_of_p ? q : p;
  return w.vertex >= 0 && w.vertex < static_cast<int>(of.vertices.size()) && inside(of.vertices[w.vertex], in, margin);
}

}  // namespace

bool find_crushed_only_witness(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut,
                               const BoundingSphere& sp, const BoundingSphere& sq, CrushedOnlyWitness& w) {
  w = CrushedOnlyWitness{};
  const double scale = detail::pair_scale(sp, sq);
  if (!kernel_would_clip(p, q, sp, sq) || !cut_crosses(p, cut, kClearance * scale)) return false;
  // A vertex inside the other body: of Q in P first (Q's corner in P's
  // crushed zone), else of P in Q.
  const double margin = kInside * scale;
  for (int pass = 0; pass < 2 && w.vertex < 0; ++pass) {
    const ConvexPolyhedron& of = pass == 0 ? q : p;
    const ConvexPolyhedron& in = pass == 0 ? p : q;
    for (int v = 0; v < static_cast<int>(of.vertices.size()); ++v)
      if (inside(of.vertices[v], in, margin)) {
        w.vertex = v;
        w.vertex_of_p = pass == 1;
        break;
      }
  }
  if (w.vertex < 0) return false;
  // The separating direction with the widest clearance.
  double widest = 0.0;
  bool found = false;
  auto consider = [&](const Vec3& n, double lambda) {
    const double g = gap(p, q, cut, n, lambda);
    if (g > kClearance * scale * (1.0 + lambda) && g > widest) widest = g, w.normal = n, w.lambda = lambda, found = true;
  };
  consider(cut.normal, 1.0);
  for (const Plane& pl : q.planes) consider(-pl.normal, best_lambda(p, cut, -pl.normal));
  if (!found) w = CrushedOnlyWitness{};
  return found;
}

bool crushed_only_witness_holds(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut,
                                const BoundingSphere& sp, const BoundingSphere& sq, const CrushedOnlyWitness& w) {
  if (w.vertex < 0 || !(w.lambda >= 0.0 && w.lambda <= kMaxLambda) || !kernel_would_clip(p, q, sp, sq)) return false;
  const double scale = detail::pair_scale(sp, sq);
  return gap(p, q, cut, w.normal, w.lambda) > kClearance * scale * (1.0 + w.lambda) &&
         cut_crosses(p, cut, kClearance * scale) && vertex_inside(p, q, w, kInside * scale);
}

}  // namespace ice
