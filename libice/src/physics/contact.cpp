// Contact forces between convex polyhedra (PHYSICS.md section 5; the force
// law and every choice are written out in docs/theory.md, "Contact").
// Narrow phase per broad-phase candidate, cheapest test first: bonded pair,
// bounding spheres, the cached separating direction, face directions of both
// bodies (pairs new this step only), and only then the exact overlap
// polyhedron (intersect, or intersect_cut for a crushed pair). The first
// three only reject pairs that are certainly apart (by a margin), so the
// forces depend on the State alone, never on the cache.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include "collide/world_shape.hpp"
#include "ice/contact.hpp"
#include "ice/step.hpp"

namespace ice {

PairForce pair_force(const ContactCoefficients& c, const Overlap& o, const Vec3& relative_velocity,
                     double reduced_mass, double friction, double dt, ContactPair& h) {
  PairForce r;
  const double kt = c.tangential_stiffness;
  if (!(o.volume > 0.0) || !(o.area > 0.0)) {
    // No elastic overlap: no force; the spring's and the overlap's stored
    // energy are released (booked by the ledger as friction / residual).
    const double len = h.tangential_spring.norm();
    r.spring_energy_change = kt > 0.0 ? -len * len / (2.0 * kt) : 0.0;
    r.elastic_energy_change = -h.elastic_energy;
    r.plastic_step = h.cut_moved || h.cut_body >= 0;
    h.cut_moved = false;
    h.tangential_spring.setZero();
    h.previous_volume = h.previous_area = h.elastic_energy = 0.0;
    h.touching = false;
    return r;
  }
  r.in_contact = true;
  const Vec3 n = o.area_vector_a / o.area;  // from A into B
  r.normal_dir = n;
  const double V = o.volume, A = o.area;
  const double kn = c.normal_stiffness, sp = c.plastic_limit;

  // Elastic part k_n V, capped at sigma_p A: the excess volume is crushed
  // (the caller cuts it off the crushed body, so the next step starts from
  // k_n V = sigma_p A).
  // (Crushing starts beyond a relative 1e-9 so a pair resting exactly at
  // the cap after a cut does not crush again from rounding.)
  double ve = V;
  if (kn * V > sp * A) {
    ve = sp * A / kn;
    if (kn * V > sp * A * (1.0 + 1e-9)) {
      r.excess_volume = V - ve;
      r.yielded = true;
    }
  }
  const double f_el = kn * ve;
  const double vn = relative_velocity.dot(n);  // > 0: separating
  // Viscous part c_n dV/dt with dV/dt = -A vn. Derived c_n gives the
  // damping ratio zeta of the linearised contact spring k_n A with the
  // pair's reduced mass: c_n A = 2 zeta sqrt(k_n A m).
  const double f_v = c.normal_damping > 0.0 ? -c.normal_damping * A * vn
                                            : -2.0 * c.damping_ratio * std::sqrt(kn * A * reduced_mass) * vn;
  const double f_n = std::clamp(f_el + f_v, 0.0, sp * A);
  r.normal = f_n;
  r.elastic = f_el;
  r.damping = (f_n - f_el) * (-vn) * dt;
  r.plastic = sp * r.excess_volume;

  // Stored normal elastic energy k_n V_e^2 / (2A): exact for a flat elastic
  // layer (face contacts and every crushed contact, whose elastic part is a
  // layer under the blunted face); 3/4 of the true value for an elastic
  // edge contact (V ~ d^2), returning to 0 when the pair separates.
  const double e_old = h.elastic_energy;
  const double e = kn * ve * ve / (2.0 * A);

  // Tangential spring: rotate into the current contact plane keeping its
  // length, add -k_t v_t dt, cap at mu f_n (dynamic Coulomb).
  Vec3 ft = h.tangential_spring;
  const double len = ft.norm();
  ft -= ft.dot(n) * n;
  const double plen = ft.norm();
  ft = plen > 0.0 ? Vec3(ft * (len / plen)) : Vec3::Zero();
  const Vec3 vt = relative_velocity - vn * n;
  Vec3 trial = ft - kt * dt * vt;
  const double cap = friction * f_n;
  const double tl = trial.norm();
  if (tl > cap) trial *= tl > 0.0 ? cap / tl : 0.0;
  const double u_old = kt > 0.0 ? len * len / (2.0 * kt) : 0.0;
  const double u_new = kt > 0.0 ? trial.squaredNorm() / (2.0 * kt) : 0.0;
  // Work done on the pair's bodies is ft . v_t dt; what the spring did not
  // store was dissipated by slip (>= 0 by construction).
  r.friction = -trial.dot(vt) * dt - (u_new - u_old);

  r.elastic_energy_change = e - e_old;
  r.plastic_step = r.yielded || h.cut_moved || h.cut_body >= 0;
  h.cut_moved = r.yielded;
  r.tangential = trial;
  r.spring_energy_change = u_new - u_old;
  r.force_b = f_n * n + trial;
  r.stored = e + u_new;
  h.tangential_spring = trial;
  h.plastic_volume += r.excess_volume;
  h.previous_volume = ve;
  h.previous_area = A;
  h.elastic_energy = e;
  h.touching = f_n > 0.0;
  return r;
}

namespace {

// Smallest gap along n between A (below) and B (above): min_B n.v - max_A n.v.
double gap_along(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& n) {
  return min_along(b, n) - max_along(a, n);
}

// A face plane of A or B that separates them by more than margin; returns
// the direction (pointing from A to B) or false.
bool find_separating_direction(const ConvexPolyhedron& a, const ConvexPolyhedron& b, double margin, Vec3& dir) {
  for (const Plane& p : a.planes) {
    double bmin = std::numeric_limits<double>::infinity();
    for (const Vec3& v : b.vertices) bmin = std::min(bmin, p.normal.dot(v));
    if (bmin - p.offset > margin && gap_along(a, b, p.normal) > margin) {
      dir = p.normal;
      return true;
    }
  }
  for (const Plane& p : b.planes) {
    double amin = std::numeric_limits<double>::infinity();
    for (const Vec3& v : a.vertices) amin = std::min(amin, p.normal.dot(v));
    if (amin - p.offset > margin && gap_along(a, b, -p.normal) > margin) {
      dir = -p.normal;
      return true;
    }
  }
  return false;
}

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

// Steps a crushed-only pair whose witness search found none waits before
// the next search (docs/theory.md, "Broad and narrow phase").
constexpr std::uint8_t witness_retry_steps = 15;

// The kind of contact a candidate is likely to be, for grouping: its
// crushed body (none, a, b, from the history), whether a body is fixed,
// and the main axis and sense of the direction from a to b.
constexpr int pair_classes = 3 * 2 * 6;
int pair_class(const Model& m, const State& s, const ContactWorkspace& cw, std::int64_t k) {
  const ContactCandidate& cd = cw.candidates[k];
  const int cut = cw.history_of[k] >= 0 ? std::clamp<int>(s.contacts[cw.history_of[k]].cut_body, -1, 1) + 1 : 0;
  const int fixed = m.kind[cd.a] == BodyKind::fixed || m.kind[cd.b] == BodyKind::fixed;
  const Vec3 d = s.position[cd.b] - s.position[cd.a];
  int axis;
  d.cwiseAbs().maxCoeff(&axis);
  return (cut * 2 + fixed) * 6 + 2 * axis + (d[axis] > 0.0);
}

}  // namespace

void contact_forces(const Model& m, State& s, Workspace& w) {
  const std::size_t nstruct = m.structures.size();
  s.structure_force.assign(nstruct, Vec3::Zero());
  s.structure_moment.assign(nstruct, Vec3::Zero());
  if (!m.switches.contact) {
    s.contacts.clear();
    s.energy.contact_elastic = 0.0;
    return;
  }
  ContactWorkspace& cw = w.contact;
  if (cw.energy_pending) book_contact_energy(m, s, cw, s.velocity, s.angular_velocity, false);
  if (!cw.built) broad_phase(m, s, w);
  const ContactCoefficients& c = cw.coeff;
  const double yield_depth = c.normal_stiffness > 0.0 ? c.plastic_limit / c.normal_stiffness : 0.0;
  const int n = m.body_count();
  const std::int64_t ncand = static_cast<std::int64_t>(cw.candidates.size());

  // History of each candidate (both lists sorted by (a, b)).
  auto less = [](const auto& p, const auto& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; };
  if (!std::is_sorted(s.contacts.begin(), s.contacts.end(), less)) std::sort(s.contacts.begin(), s.contacts.end(), less);
  cw.history_of.assign(ncand, -1);
  for (std::size_t i = 0, j = 0; i < cw.candidates.size() && j < s.contacts.size();) {
    const auto& p = cw.candidates[i];
    const auto& q = s.contacts[j];
    if (p.a == q.a && p.b == q.b) {
      cw.history_of[i] = static_cast<std::int32_t>(j);
      ++i, ++j;
    } else if (less(p, q)) {
      ++i;
    } else {
      ++j;
    }
  }

  const double dt = m.dt;
  // A slot is written only when its pair touches or just stopped touching,
  // so the large slots of pairs that stay apart are never touched.
  if (cw.slot_active.size() != cw.slot.size()) cw.slot_active.assign(cw.slot.size(), 1);
  auto reject = [&cw](std::int64_t k) {
    if (!cw.slot_active[k]) return;
    cw.slot[k].active = 0;
    cw.slot_active[k] = 0;
  };
  std::int64_t sphere_rejects = 0, plane_rejects = 0, clipped = 0, touching = 0, witnessed = 0;
  // The candidates that can touch: not bonded by an intact beam, bounding
  // spheres within reach. Only their bodies need world shapes (an intact
  // sheet needs none: updating every shape would cost more than all else).
  cw.live.resize(ncand);
  cw.need_world.assign(n, 0);
#pragma omp parallel for schedule(static) reduction(+ : sphere_rejects)
  for (std::int64_t k = 0; k < ncand; ++k) {
    const ContactCandidate& cd = cw.candidates[k];
    const int a = cd.a, b = cd.b;
    cw.live[k] = 0;
    if (cd.beam >= 0 && cd.beam < static_cast<int>(s.bond.size()) && s.bond[cd.beam] != BondState::broken) {
      reject(k);
      continue;
    }
    const double rsum = m.radius[a] + m.radius[b];
    const double margin = 1e-9 * std::max(1.0, rsum);
    if ((s.position[b] - s.position[a]).squaredNorm() > (rsum + margin) * (rsum + margin)) {
      ++sphere_rejects;
      reject(k);
      continue;
    }
    cw.live[k] = static_cast<std::uint8_t>(1 + pair_class(m, s, cw, k));
    std::atomic_ref<std::uint8_t>(cw.need_world[a]).store(1, std::memory_order_relaxed);
    std::atomic_ref<std::uint8_t>(cw.need_world[b]).store(1, std::memory_order_relaxed);
  }
  // (fixed bodies keep the world shapes of the last rebuild)
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (cw.need_world[i] && m.kind[i] != BodyKind::fixed) {
      update_world_shape(m.shape[i], s.orientation[i].toRotationMatrix(), s.position[i], cw.world[i]);
      cw.world_sphere[i] = bounding_sphere(cw.world[i]);
    }

  // The live candidates grouped by the kind of contact they are likely to
  // be (pair_class): similar pairs take similar branches through the
  // kernel, so grouped they are predicted better. Each pair writes only its
  // own slot: the order changes no result.
  std::array<std::int64_t, pair_classes + 1> start{};
  for (std::int64_t k = 0; k < ncand; ++k)
    if (cw.live[k]) ++start[cw.live[k]];
  for (int c = 0; c < pair_classes; ++c) start[c + 1] += start[c];
  const std::int64_t nlive = start[pair_classes];
  cw.live_order.resize(nlive);
  for (std::int64_t k = 0; k < ncand; ++k)
    if (cw.live[k]) cw.live_order[start[cw.live[k] - 1]++] = k;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : plane_rejects, clipped, touching, witnessed)
  for (std::int64_t i = 0; i < nlive; ++i) {
    const std::int64_t k = cw.live_order[i];
    const ContactCandidate& cd = cw.candidates[k];
    ContactSlot& slot = cw.slot[k];
    const int a = cd.a, b = cd.b;
    const double margin = 1e-9 * std::max(1.0, m.radius[a] + m.radius[b]);
    const ConvexPolyhedron& wa = cw.world[a];
    const ConvexPolyhedron& wb = cw.world[b];
    const BoundingSphere &sa = cw.world_sphere[a], &sb = cw.world_sphere[b];
    if (cw.has_plane[k] && gap_along(wa, wb, cw.separating_plane[k].normal) > margin) {
      ++plane_rejects;
      reject(k);
      continue;
    }
    // A pair that touched at the last step most likely still does: the
    // face-direction search would only cost time (intersect rejects apart
    // pairs by itself, with the same result).
    Vec3 dir;
    if (cw.history_of[k] < 0 && find_separating_direction(wa, wb, margin, dir)) {
      cw.separating_plane[k].normal = dir;
      cw.has_plane[k] = 1;
      ++plane_rejects;
      reject(k);
      continue;
    }
    cw.has_plane[k] = 0;
    ++clipped;
    // The pair's history, updated in its slot (a rejected pair's slot
    // history is never read).
    ContactPair& h = slot.history;
    if (cw.history_of[k] >= 0) {
      h = s.contacts[cw.history_of[k]];
    } else {
      h = ContactPair{};
      h.a = a, h.b = b;
    }
    // The elastic overlap: with the crushed body's cut applied, if any.
    Overlap o;
    bool only_crushed = false;  // the bodies overlap, but not beyond the cut
    if (h.cut_body >= 0) {
      const bool cut_a = h.cut_body == 0;
      const int cb = cut_a ? a : b;
      const Mat3 R = s.orientation[cb].toRotationMatrix();
      Plane cut;
      cut.normal = R * h.cut_normal;
      cut.offset = h.cut_offset + cut.normal.dot(s.position[cb]);
      const ConvexPolyhedron &wp = cut_a ? wa : wb, &wq = cut_a ? wb : wa;
      const BoundingSphere &sp = cut_a ? sa : sb, &sq = cut_a ? sb : sa;
      // A pair that overlapped only in crushed volume at the last step
      // usually still does: its witness proves it for a few support
      // evaluations, with the result intersect_cut would give.
      if (crushed_only_witness_holds(wp, wq, cut, sp, sq, slot.witness)) {
        only_crushed = true;
        ++witnessed;
      } else {
        UncutOverlap uncut;
        o = intersect_cut(wa, wb, cut, cut_a, sa, sb, uncut);
        slot.witness = CrushedOnlyWitness{};
        if (o.empty() || !(o.area > 0.0)) {
          // Nothing beyond the cut: is there anything within it? (The cut
          // pass often shows it; else the full overlap says.)
          bool overlapping = uncut == UncutOverlap::overlapping;
          if (uncut == UncutOverlap::unknown) {
            const Overlap full = intersect(wa, wb, sa, sb);
            overlapping = !full.empty() && full.area > 0.0;
          }
          if (!overlapping) {
            reject(k);
            continue;  // apart: the cut is forgotten
          }
          o = Overlap{};
          only_crushed = true;
          // (a pair with no witness now, e.g. crossing edge to edge with
          // no vertex inside, seldom has one at the next step: wait)
          if (slot.witness_wait > 0) --slot.witness_wait;
          else if (!find_crushed_only_witness(wp, wq, cut, sp, sq, slot.witness)) slot.witness_wait = witness_retry_steps;
        }
      }
    } else {
      o = intersect(wa, wb, sa, sb);
      if (o.empty() || !(o.area > 0.0)) {
        reject(k);
        continue;
      }
    }
    const Vec3 ra = o.centroid - s.position[a], rb = o.centroid - s.position[b];
    const Vec3 vrel = only_crushed ? Vec3::Zero()
                            : Vec3((s.velocity[b] + s.angular_velocity[b].cross(rb)) -
                                   (s.velocity[a] + s.angular_velocity[a].cross(ra)));
    // Reduced mass for the derived damping: fixed bodies count as infinitely
    // heavy, driven ones with their own mass.
    auto inverse_mass = [&](int i) { return m.kind[i] != BodyKind::fixed && m.mass[i] > 0.0 ? 1.0 / m.mass[i] : 0.0; };
    const double inv = inverse_mass(a) + inverse_mass(b);
    const double reduced = inv > 0.0 ? 1.0 / inv : 0.0;
    slot.result = pair_force(c, o, vrel, reduced, pair_friction(m, c, a, b), dt, h);
    if (slot.result.yielded) crush(m, s, wa, wb, sa, sb, o, yield_depth, h);
    slot.active = 1;
    cw.slot_active[k] = 1;
    ++touching;
    slot.point = only_crushed ? Vec3(0.5 * (s.position[a] + s.position[b])) : o.centroid;
    slot.arm_a = slot.point - s.position[a];
    slot.arm_b = slot.point - s.position[b];
    slot.relative_velocity = vrel;
    slot.force_b = slot.result.force_b;
    slot.torque_a = slot.arm_a.cross(-slot.force_b);
    slot.torque_b = slot.arm_b.cross(slot.force_b);
  }
  cw.sphere_rejects += sphere_rejects;
  cw.plane_rejects += plane_rejects;
  cw.clipped += clipped;
  cw.touching += touching;
  cw.witnessed += witnessed;

  // History, loads on structures and energy terms, in candidate order.
  s.contacts.clear();
  double stored = 0.0;
  const bool have_structure_of = m.structure_of.size() == static_cast<std::size_t>(n);
  for (std::int64_t k = 0; k < ncand; ++k) {
    if (!cw.slot_active[k]) continue;
    const ContactSlot& slot = cw.slot[k];
    s.contacts.push_back(slot.history);
    stored += slot.result.stored;
    if (have_structure_of) {
      const ContactCandidate& cd = cw.candidates[k];
      const int sa = m.structure_of[cd.a], sb = m.structure_of[cd.b];
      if (sa >= 0 && sa < static_cast<int>(nstruct)) {
        s.structure_force[sa] -= slot.force_b;
        s.structure_moment[sa] += slot.point.cross(-slot.force_b);
      }
      if (sb >= 0 && sb < static_cast<int>(nstruct)) {
        s.structure_force[sb] += slot.force_b;
        s.structure_moment[sb] += slot.point.cross(slot.force_b);
      }
    }
  }
  s.energy.contact_elastic = stored;
  cw.energy_pending = true;
}

void record_contact_energy(const Model& m, State& s, Workspace& w) {
  if (!m.switches.contact) return;
  book_contact_energy(m, s, w.contact, w.velocity_mid, w.angular_velocity_mid, true);
}

void gather_contacts(const Model& m, const State& s, Workspace& w) {
  if (!m.switches.contact) return;
  const ContactWorkspace& cw = w.contact;
  const std::size_t nb = w.force.size();
  const bool compact = cw.slot_active.size() == cw.slot.size();
  for (std::size_t k = 0; k < cw.candidates.size(); ++k) {
    if (!(compact ? cw.slot_active[k] : cw.slot[k].active)) continue;
    const ContactSlot& slot = cw.slot[k];
    if (!slot.active) continue;
    const std::size_t a = cw.candidates[k].a, b = cw.candidates[k].b;
    if (a >= nb || b >= nb) continue;
    w.force[a] -= slot.force_b;
    w.torque[a] += slot.torque_a;
    w.force[b] += slot.force_b;
    w.torque[b] += slot.torque_b;
  }
}

double contact_time_step_limit(const Model& m) {
  if (!m.switches.contact) return std::numeric_limits<double>::infinity();
  const ContactCoefficients c = contact_coefficients(m);
  // Per moving body: the stiffest contact it can have is a full face pressed
  // flat (k_n x largest face area) or the tangential spring, against an
  // equal partner (reduced mass m/2). Central-difference limit 2/omega,
  // shortened by the damping ratio: 2/omega (sqrt(1 + zeta^2) - zeta).
  double omega2 = 0.0;
  for (int i = 0; i < m.body_count(); ++i) {
    if (!(m.inv_mass[i] > 0.0)) continue;
    const ConvexPolyhedron& p = m.shape[i];
    double amax = 0.0;
    for (const auto& f : p.faces) {
      Vec3 s = Vec3::Zero();
      for (std::size_t k = 0; k < f.size(); ++k) s += p.vertices[f[k]].cross(p.vertices[f[(k + 1) % f.size()]]);
      amax = std::max(amax, 0.5 * s.norm());
    }
    const double k = std::max(c.normal_stiffness * amax, c.tangential_stiffness);
    omega2 = std::max(omega2, 2.0 * k * m.inv_mass[i]);
  }
  if (!(omega2 > 0.0)) return std::numeric_limits<double>::infinity();
  const double zeta = c.normal_damping > 0.0 ? 0.0 : c.damping_ratio;  // fixed c_n: no per-pair ratio
  return 2.0 / std::sqrt(omega2) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

}  // namespace ice
