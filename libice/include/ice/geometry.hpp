// Convex polyhedra: construction, validation, exact mass properties,
// half-space clipping and the intersection of two polyhedra used by the
// volume-based contact (docs/theory.md, "Contact") and by buoyancy ("Water").
#pragma once
#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include "ice/types.hpp"

namespace ice {

// The half-space n.x <= offset, with n a unit outward normal.
struct Plane {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;
  double signed_distance(const Vec3& p) const { return normal.dot(p) - offset; }
};

struct ConvexPolyhedron {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;  // vertex loops, counter-clockwise seen from outside
  std::vector<Plane> planes;            // one per face, outward unit normal

  // Convex hull of a point set; throws ice::Error when degenerate (fewer than
  // four non-coplanar points).
  static ConvexPolyhedron from_points(std::span<const Vec3> points);
  // Plan polygon (convex, counter-clockwise, seen from +z) extruded from
  // z_bottom to z_top. Throws ice::Error if not convex, not CCW or degenerate.
  static ConvexPolyhedron prism(std::span<const Vec2> plan, double z_bottom, double z_top);
  static ConvexPolyhedron box(const Vec3& lo, const Vec3& hi);

  // x -> R x + t, applied to vertices and planes (R a rotation).
  ConvexPolyhedron transformed(const Mat3& R, const Vec3& t) const;

  // Throws ice::Error naming the first problem: empty, non-planar face,
  // non-convex (a vertex outside a face plane by more than tol), wrong
  // orientation, zero volume. Lengths are compared with tol x max(1, size),
  // size the bounding-box diagonal, so tol is relative for large bodies.
  void validate(double tol = 1e-9) const;

  bool empty() const { return vertices.empty(); }
};

// Centre (mean of the vertices) and the radius that encloses every vertex:
// the cheap rejection test of intersect() and of broad phases.
struct BoundingSphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};
BoundingSphere bounding_sphere(const ConvexPolyhedron& p);

// The extent of p along u: the largest and smallest u.x over its vertices
// (-inf / +inf when empty). Inline: contact's cached-plane rejection calls
// them for every near pair.
inline double max_along(const ConvexPolyhedron& p, const Vec3& u) {
  double m = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : p.vertices) m = std::max(m, u.dot(v));
  return m;
}
inline double min_along(const ConvexPolyhedron& p, const Vec3& u) {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec3& v : p.vertices) m = std::min(m, u.dot(v));
  return m;
}

// Mass properties for uniform unit density: multiply volume and inertia by
// the density. Inertia is about the centroid, in the polyhedron's axes.
struct MassProperties {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};
MassProperties mass_properties(const ConvexPolyhedron& p);

// The part of p inside the half-space (signed_distance <= 0). Empty
// polyhedron (no vertices) when p lies wholly outside; p itself when wholly
// inside. Vertices within 1e-12 of the position scale of the plane are
// snapped onto it. Allocates (builds topology); buoyancy uses clipped_volume.
ConvexPolyhedron clip(const ConvexPolyhedron& p, const Plane& h);

// Volume, centroid and cut-face area of the part of p inside the half-space,
// without building the clipped polyhedron (fast path used for buoyancy; no
// heap allocation for up to 64 vertices). Wholly outside: all zero. Wholly
// inside: p's volume and centroid, cut_area 0.
struct ClippedVolume {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  double cut_area = 0.0;  // area of the section of p by the plane (waterplane area)
};
ClippedVolume clipped_volume(const ConvexPolyhedron& p, const Plane& h);

// The overlap polyhedron of two convex polyhedra, reduced to what the
// contact model needs.
//  volume        V = |A n B|
//  centroid      centroid of A n B (force application point)
//  area_vector_a S_A = sum over faces of A n B lying on A's surface of
//                area x A's outward normal. S_A = -S_B, and S_A = -dV/dt_B
//                (t_B a translation of B), so n = S_A/|S_A| points from A
//                into B and a repulsive force on B acts along +n.
//  area          |S_A|, the contact area.
//  area_moment_a M_A = the same faces' integral of (x - centroid) x A's
//                outward normal dA. With S_A, the volume's change to first
//                order when the bodies move rigidly by displacements d_a,
//                d_b at the centroid and turn by theta_a, theta_b:
//                dV = -S_A . (d_b - d_a) - M_A . (theta_b - theta_a).
// Faces of A and B that are coplanar (within a tolerance of 1e-12 of the
// pair's size and position scale) with the same outward normal are counted
// once, on A. Coplanar faces with opposite normals mean the bodies only
// touch: empty overlap. Identical bodies give V = |A| and S_A = 0.
// No heap allocation for polyhedra of up to 64 vertices and 64 faces with
// vertices x faces <= 1024 (larger ones take a general path, same result).
struct Overlap {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Vec3 area_vector_a = Vec3::Zero();
  double area = 0.0;
  Vec3 area_moment_a = Vec3::Zero();
  bool empty() const { return volume <= 0.0; }
};
Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b);

// Two more sums over the overlap's faces on A's surface (y = x - centroid,
// n_A A's outward normal), for moving the centroid to first order when the
// bodies move rigidly (docs/theory.md, "Overlaps between exact steps"):
//  translation G_A = integral of y n_A^T dA,
//  rotation    H_A = integral of y (y x n_A)^T dA.
// B moved by d and turned by theta about the centroid (relative to A)
// moves the centroid by [(V I - G_A) d - H_A theta] / V to first order
// (the face-of-B sums are V I - G_A and -H_A: the overlap's surface is
// closed). They need the faces' second moments of area, so the kernel sums
// them only when asked.
struct OverlapMoments {
  Mat3 translation = Mat3::Zero();  // [m^3]
  Mat3 rotation = Mat3::Zero();     // [m^4]
};
Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b, OverlapMoments& moments);
// The same with the bodies' bounding spheres given (bounding_sphere(a),
// bounding_sphere(b)), for callers that have them and have rejected near
// misses already (contact): the early face-plane exit is skipped, which
// saves its cost on overlapping pairs. The same result, up to rounding for
// bodies that touch exactly (the later test reads other distance bits).
Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const BoundingSphere& sa,
                  const BoundingSphere& sb);

// The overlap of A cut by the half-space `cut` (cut_a true) and B, or of A
// and B cut (cut_a false): intersect(clip(a, cut), b) (resp. intersect(a,
// clip(b, cut))) to rounding, in one pass without building the clipped
// polyhedron (the elastic overlap of a crushed pair, whose crushed body is
// blunted by a cut). No heap allocation within the fast path's limits (the
// cut counts as one more plane of its body).
Overlap intersect_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a);
// (with the spheres given: as intersect above)
Overlap intersect_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a,
                      const BoundingSphere& sa, const BoundingSphere& sb);
// When the cut overlap is empty, whether A and B without the cut overlap,
// where the cut pass shows it for free (to rounding): `overlapping` (a
// vertex of one lies inside the other by over 1e6 x the coplanarity
// tolerance, i.e. 1e-6 x (r_a + r_b + the largest |coordinate| of the two
// sphere centres): intersect(a, b) is not empty, though its area is zero
// when one body lies wholly inside the other), `apart` (a face plane of one
// has the other wholly on or outside it; the cut removes nothing and A n B
// is empty; or the bounding spheres miss), else `unknown`. A crushed pair
// that overlaps only in crushed volume then needs no second pass to know
// it still overlaps.
enum class UncutOverlap : std::int8_t { unknown, overlapping, apart };
// moments: also OverlapMoments, when not null.
Overlap intersect_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a,
                      const BoundingSphere& sa, const BoundingSphere& sb, UncutOverlap& uncut,
                      OverlapMoments* moments = nullptr);

// A witness that a crushed pair overlaps only in crushed volume: P (the
// crushed body) cut by `cut` does not meet Q, while P and Q overlap. Found
// once from the bodies, it is checked again at later steps with a few
// support evaluations instead of intersect_cut (contact keeps one per
// pair). It proves:
//  - separation: max over P's vertices of (normal - lambda cut.normal).x +
//    lambda cut.offset (lambda >= 0, a bound on normal.x over P cut) lies
//    below min over Q's vertices of normal.x, by a clearance of 1e-9 x the
//    pair's scale (r_p + r_q + the largest |coordinate| of the two sphere
//    centres, the scale of intersect's tolerances) x (1 + lambda);
//  - overlap: vertex `vertex` of Q (of P if vertex_of_p) lies inside the
//    other body by twice the margin of intersect_cut's `overlapping`
//    verdict;
//  - the cut removes part of P, not all of it; both bodies are within
//    intersect's fast path and their spheres within reach.
// So when it holds, intersect_cut(P, Q, cut, ...) with the same spheres is
// empty with verdict UncutOverlap::overlapping. World frame; any witness
// may be checked against any pair (a stale one fails, or is still a valid
// proof).
struct CrushedOnlyWitness {
  Vec3 normal = Vec3::Zero();
  double lambda = 0.0;
  int vertex = -1;  // -1: none
  bool vertex_of_p = false;
};
// False (and w cleared) when none is found: the candidate directions are
// the cut's normal and the inward normals of Q's faces.
bool find_crushed_only_witness(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut,
                               const BoundingSphere& sp, const BoundingSphere& sq, CrushedOnlyWitness& w);
bool crushed_only_witness_holds(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut,
                                const BoundingSphere& sp, const BoundingSphere& sq, const CrushedOnlyWitness& w);

namespace detail {
// intersect() forced through its general (heap) path; for tests that check
// both paths give identical bits.
Overlap intersect_general_path(const ConvexPolyhedron& a, const ConvexPolyhedron& b);
}  // namespace detail

}  // namespace ice
