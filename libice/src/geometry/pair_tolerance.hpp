// The tolerances of a pair of bodies and the limits of intersect's fast
// path, shared by intersect and the crushed-only witness so that the
// witness's conclusions hold for the kernel's own tests.
#pragma once
#include "ice/geometry.hpp"

namespace ice::detail {

// Relative tolerance of the coplanar-face rule (intersect.cpp): faces are one
// plane within kCoplanar x pair_scale.
constexpr double kCoplanar = 1e-12;
// An empty cut overlap's uncut bodies certainly overlap when a vertex of one
// lies inside the other by kInsideFactor x the coplanar tolerance.
constexpr double kInsideFactor = 1e6;

// Size plus position scale of a pair: the rounding of its plane distances
// is relative to this.
inline double pair_scale(const BoundingSphere& sa, const BoundingSphere& sb) {
  return sa.radius + sb.radius + sa.center.cwiseAbs().maxCoeff() + sb.center.cwiseAbs().maxCoeff();
}

// Limits of intersect's fast path (faces and vertices per body: the width
// of its bit masks; entries of each vertex-to-plane distance table).
constexpr size_t kMaxFaces = 64;
constexpr size_t kMaxEntries = 1024;

// p's side of the fast path fits; extra: q has a cut plane (one more plane).
inline bool small_enough(const ConvexPolyhedron& p, const ConvexPolyhedron& q, size_t extra = 0) {
  return p.faces.size() <= kMaxFaces && p.vertices.size() <= kMaxFaces && q.planes.size() + extra <= kMaxFaces &&
         p.vertices.size() * (q.planes.size() + extra) <= kMaxEntries;
}

}  // namespace ice::detail
