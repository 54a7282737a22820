// Local crushing (docs/theory.md, "Contact", crushing): after a step where
// a pair's elastic force exceeded the plastic cap, the crushed body is cut by
// a body-fixed plane at the depth where the elastic overlap left is at the
// cap, so the next step starts from k_n V_e = sigma_p A_e.
#include <algorithm>
#include <cmath>

#include "contact/contact.hpp"

namespace ice {

namespace {

// The body to crush (0: a, 1: b, -1: neither can): the ice one against a
// structure or fixed body; between two moving bodies the one meeting the
// contact with an edge or corner rather than a face (its face normals less
// aligned with n, from a into b). Chosen anew on every crushing step (a
// block that tips over may now press with a face), but the body that has
// the cut keeps it unless the other is clearly the one meeting the contact
// with an edge (no flipping on near-ties).
int crushed_body(const Model& m, const ConvexPolyhedron& wa, const ConvexPolyhedron& wb, const Vec3& n,
                 const ContactPair& h) {
  auto crushable = [&](int i) { return m.kind[i] != BodyKind::fixed && m.role[i] != BodyRole::structure; };
  if (crushable(h.a) != crushable(h.b)) return crushable(h.a) ? 0 : 1;
  if (!crushable(h.a)) return -1;
  double align_a = -1.0, align_b = -1.0;
  for (const Plane& p : wa.planes) align_a = std::max(align_a, p.normal.dot(n));
  for (const Plane& p : wb.planes) align_b = std::max(align_b, -p.normal.dot(n));
  constexpr double keep = 0.01;
  if (h.cut_body == 0 && align_a < align_b + keep) return 0;
  if (h.cut_body == 1 && align_b < align_a + keep) return 1;
  return align_a < align_b - 1e-9 ? 0 : 1;
}

// The cut u.x <= lo + tau of the crushed body (cut_a: body a) at the depth
// where the elastic overlap left is at the plastic cap, V_e = y A_e
// (y = sigma_p / k_n); lo is where the two bodies' extents along u start to
// overlap, depth how far they overlap, full their whole overlap.
// g(tau) = V_e(tau) - y A_e(tau) is negative for a thin kept layer and
// positive with no cut. First guess tau = depth y A / V from the full
// overlap: exact for every overlap that grows as a power of the depth from
// lo (a slab, a wedge, a corner: V ~ tau^p gives tau = p y). Then the root
// is bracketed: bisection while nothing is kept below it (the overlap can
// start well above lo, where a tilted body's corner meets the other), then
// regula falsi (Illinois). Accepted with V_e at 90-100 % of the cap.
Plane cut_at_cap(const ConvexPolyhedron& wa, const ConvexPolyhedron& wb, const BoundingSphere& sa,
                 const BoundingSphere& sb, bool cut_a, const Vec3& u, double lo, double depth, double y,
                 const Overlap& full) {
  Plane cut;
  cut.normal = u;
  auto kept = [&](double tau) {
    cut.offset = lo + tau;
    return intersect_cut(wa, wb, cut, cut_a, sa, sb);
  };
  // Bracket: g <= 0 at t_lo (or nothing kept there), g > 0 at t_hi.
  double t_lo = 0.0, g_lo = -y * full.area;
  double t_hi = depth, g_hi = full.volume - y * full.area;
  bool lo_keeps = false;  // the overlap kept at t_lo is not empty (g_lo is real)
  int last_side = 0;
  double tau = std::clamp(depth * y * full.area / full.volume, 0.0, depth);
  // Bisection needs about log2(depth / y) probes to reach a kept layer.
  const int max_probes = 8 + static_cast<int>(std::ceil(std::log2(std::max(2.0, depth / y))));
  for (int probe = 1;; ++probe) {
    const Overlap e = kept(tau);
    const bool nothing = e.empty() || !(e.area > 0.0);
    const double g = nothing ? 0.0 : e.volume - y * e.area;
    if (!nothing && g <= 0.0 && g >= -0.1 * y * e.area) return cut;
    const int side = nothing || g <= 0.0 ? -1 : 1;
    if (side < 0) {
      if (!nothing) {
        t_lo = tau, g_lo = g, lo_keeps = true;
      } else if (!lo_keeps) {
        t_lo = tau;  // (nothing kept above a kept layer can only be rounding)
      }
    } else {
      t_hi = tau, g_hi = g;
    }
    if (probe == max_probes) {
      // The side that keeps an elastic overlap: below the cap if there is
      // one, else above it (crushed again next step).
      cut.offset = lo + (lo_keeps ? t_lo : t_hi);
      return cut;
    }
    if (!lo_keeps) {
      tau = 0.5 * (t_lo + t_hi);
    } else {
      if (side == last_side) (side < 0 ? g_hi : g_lo) *= 0.5;  // Illinois: do not creep from one side
      tau = t_lo + (t_hi - t_lo) * (-g_lo) / (g_hi - g_lo);     // regula falsi
      if (!(tau > t_lo && tau < t_hi)) tau = 0.5 * (t_lo + t_hi);
    }
    last_side = side;
  }
}

}  // namespace

// Cuts the crushed body at the depth where the elastic overlap left is at
// the plastic cap (cut_at_cap), made afresh on every crushing step from the
// bodies' full overlap: the crushed flat is formed by what presses on it,
// and never keeps a flat that has drifted out of parallel with the face
// pressing on it (whose elastic overlap would be a sliver, its cap
// sigma_p A_e collapsed).
// elastic: the pair's elastic overlap this step, which is the full overlap
// when the pair had no cut (then not computed again).
void crush(const Model& m, const State& s, const ConvexPolyhedron& wa, const ConvexPolyhedron& wb,
           const BoundingSphere& sa, const BoundingSphere& sb, const Overlap& elastic, double yield_depth,
           ContactPair& h) {
  const Overlap full = h.cut_body < 0 ? elastic : intersect(wa, wb, sa, sb);
  if (full.empty() || !(full.area > 0.0) || !(full.volume > yield_depth * full.area)) return;
  const Vec3 n = full.area_vector_a / full.area;  // from A into B
  const int cut_body = crushed_body(m, wa, wb, n, h);
  if (cut_body < 0) return;  // neither can crush: the force stays capped, nothing is cut
  const ConvexPolyhedron& crushed = cut_body == 0 ? wa : wb;
  const ConvexPolyhedron& other = cut_body == 0 ? wb : wa;
  // The flat is cut parallel to the other body's face that presses on it
  // (the one facing the crushed body, within 20 degrees of n): with the
  // cap's yield depth y ~ 25 um, a flat tilted by as little as 1e-3 rad to
  // the face would leave only a sliver of it in contact. (n itself leans
  // off the face where the bodies overlap deeply, through the side faces in
  // the overlap.) A body meeting it with an edge or a corner is crushed
  // square to n.
  // (The facing face must also pass through the overlap: within twice its
  // mean thickness of the centroid, so that a face of a faceted body that
  // the overlap never reaches is not taken.)
  Vec3 u = cut_body == 0 ? n : Vec3(-n);  // from the crushed body into the other
  const Plane* facing = nullptr;
  for (const Plane& p : other.planes)
    if (!facing || p.normal.dot(u) < facing->normal.dot(u)) facing = &p;
  const double reach = 2.0 * full.volume / full.area + yield_depth;
  if (facing && -facing->normal.dot(u) >= std::cos(20.0 * pi / 180.0) &&
      std::abs(facing->signed_distance(full.centroid)) <= reach)
    u = -facing->normal;
  const double lo = std::max(min_along(crushed, u), min_along(other, u));
  const double depth = std::min(max_along(crushed, u), max_along(other, u)) - lo;
  if (!(depth > 0.0)) return;
  const Plane cut = cut_at_cap(wa, wb, sa, sb, cut_body == 0, u, lo, depth, yield_depth, full);
  const int cb = cut_body == 0 ? h.a : h.b;
  const Mat3 R = s.orientation[cb].toRotationMatrix();
  h.cut_body = static_cast<std::int8_t>(cut_body);
  h.cut_normal = R.transpose() * cut.normal;
  h.cut_offset = cut.offset - cut.normal.dot(s.position[cb]);
}

}  // namespace ice
