// The narrow phase (docs/theory.md, "Contact", narrow phase): contact
// forces for the broad phase's candidates, in named phases:
//   match_histories -> cull_candidates -> order_live_candidates
//   -> narrow_loop (exact overlaps, force law, crushing)
//   -> store_pairs_and_structure_loads.
// Per candidate, cheapest test first: bonded pair, bounding spheres, the
// cached separating direction, face directions of both bodies (pairs new
// this step only), and only then the exact overlap polyhedron (intersect,
// or intersect_cut for a crushed pair). The first three only reject pairs
// that are certainly apart (by a margin), so the forces depend on the State
// alone, never on the cache. With ContactParams::overlap_refresh_steps > 1,
// a crushed pair's overlap between exact ones is updated from the last
// exact one (kept in State::contact_references, so also a function of the
// State).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "contact/contact.hpp"
#include "contact/thread_shares.hpp"
#include "contact/world_shape.hpp"
#include "util/prefetch.hpp"

namespace ice {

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

// Steps a crushed-only pair whose witness search found none waits before
// the next search (docs/theory.md, "Contact", narrow phase).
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

// A slot is written only when its pair touches or just stopped touching,
// so the large slots of pairs that stay apart are never touched.
void forget_slot(ContactWorkspace& cw, std::int64_t k) {
  if (!cw.slot_active[k]) return;
  cw.slot[k].active = 0;
  cw.slot_active[k] = 0;
}

// Each candidate's index in s.contacts (the pair's history from the last
// step) or -1.
void match_histories(State& s, ContactWorkspace& cw) {
  const std::int64_t ncand = static_cast<std::int64_t>(cw.candidates.size());
  // History of each candidate (both lists sorted by (a, b)).
  auto less = [](const auto& p, const auto& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; };
  if (!std::is_sorted(s.contacts.begin(), s.contacts.end(), less)) {
    // (histories set by hand: the steps store them sorted. Any references
    // no longer line up with them; the next overlaps are exact.)
    std::sort(s.contacts.begin(), s.contacts.end(), less);
    s.contact_references.clear();
  }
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
}

void cull_candidates(const Model& m, const State& s, ContactWorkspace& cw) {
  const int n = m.body_count();
  const std::int64_t ncand = static_cast<std::int64_t>(cw.candidates.size());
  std::int64_t sphere_rejects = 0;
  // The candidates that can touch: not bonded by an intact beam, bounding
  // spheres within reach. Only their bodies need world shapes (an intact
  // sheet needs none: updating every shape would cost more than all else).
  cw.live.resize(ncand);
  cw.need_world.assign(n, 0);
#pragma omp parallel for schedule(static) reduction(+ : sphere_rejects) if (ncand > parallel_threshold)
  for (std::int64_t k = 0; k < ncand; ++k) {
    const ContactCandidate& cd = cw.candidates[k];
    const int a = cd.a, b = cd.b;
    cw.live[k] = 0;
    if (cd.beam >= 0 && cd.beam < static_cast<int>(s.bond.size()) && s.bond[cd.beam] != BondState::broken) {
      forget_slot(cw, k);
      continue;
    }
    const double rsum = m.radius[a] + m.radius[b];
    const double margin = 1e-9 * std::max(1.0, rsum);
    if ((s.position[b] - s.position[a]).squaredNorm() > (rsum + margin) * (rsum + margin)) {
      ++sphere_rejects;
      forget_slot(cw, k);
      continue;
    }
    cw.live[k] = static_cast<std::uint8_t>(1 + pair_class(m, s, cw, k));
    std::atomic_ref<std::uint8_t>(cw.need_world[a]).store(1, std::memory_order_relaxed);
    std::atomic_ref<std::uint8_t>(cw.need_world[b]).store(1, std::memory_order_relaxed);
  }
  assign_thread_shares(m, s, cw);
  // (fixed bodies keep the world shapes of the last rebuild)
  for_each_body_by_share(cw, n > parallel_threshold, [&](int i) {
    if (cw.need_world[i] && m.kind[i] != BodyKind::fixed) {
      update_world_shape(m.shape[i], s.orientation[i].toRotationMatrix(), s.position[i], cw.world[i]);
      cw.world_sphere[i] = bounding_sphere(cw.world[i]);
    }
  });
  cw.sphere_rejects += sphere_rejects;
}

void order_live_candidates(ContactWorkspace& cw) {
  const std::int64_t ncand = static_cast<std::int64_t>(cw.candidates.size());
  // The live candidates grouped by the kind of contact they are likely to
  // be (pair_class): similar pairs take similar branches through the
  // kernel, so grouped they are predicted better. Each pair writes only its
  // own slot: the order changes no result.
  // Grouped first by thread share (body a's), then by class.
  const int groups = cw.shares * pair_classes;
  std::vector<std::int64_t> start(groups + 1, 0);
  auto group_of = [&](std::int64_t k) { return cw.body_share[cw.candidates[k].a] * pair_classes + cw.live[k] - 1; };
  for (std::int64_t k = 0; k < ncand; ++k)
    if (cw.live[k]) ++start[group_of(k) + 1];
  for (int g = 0; g < groups; ++g) start[g + 1] += start[g];
  const std::int64_t nlive = start[groups];
  cw.share_live_start.resize(cw.shares + 1);
  for (int t = 0; t <= cw.shares; ++t) cw.share_live_start[t] = start[t * pair_classes];
  cw.live_order.resize(nlive);
  for (std::int64_t k = 0; k < ncand; ++k)
    if (cw.live[k]) cw.live_order[start[group_of(k)]++] = k;
}

// Counts of the narrow loop (ContactWorkspace's statistics).
struct NarrowCounts {
  std::int64_t plane_rejects = 0, clipped = 0, touching = 0, witnessed = 0, predicted = 0;
};

// The largest change of volume from the reference, relative to it, that
// the update may give; beyond it the overlap is exact (docs/theory.md,
// "Overlaps between exact steps": a thin layer's shape, and so the update's
// error, changes fast with the approach).
constexpr double overlap_update_tolerance = 0.01;

// The overlap of a crushed pair from its last exact one, to first order in
// the bodies' motion since (docs/theory.md, "Overlaps between exact
// steps"): with d = d_b - d_a the relative displacement of the reference
// centroid x_0 carried by each body and theta = theta_b - theta_a the
// relative turn, both taken in a's frame of the reference (S_A, M_A, G_A
// and H_A are sums over a's faces, so they move with a), dV = -S_A . d -
// M_A . theta and the centroid is x_0 carried by a plus
// [(V_0 I - G_A) d - H_A theta] / V (that shift carries a thin layer's
// rocking stiffness); the area vector and moment turn with a, the area is
// kept.
// False when the overlap must be exact: an uncut pair (its overlap, an edge
// or a corner, grows faster than linearly with the approach: the update
// would lag it, one way), no reference, a reference refresh - 1 steps old,
// an update that would separate the pair or crush it (either changes the
// overlap's shape, which the update does not follow) or change its volume
// by more than overlap_update_tolerance.
bool predicted_overlap(const Model& m, const State& s, const ContactCoefficients& c, const ContactPair& h,
                       const ContactReference& r, Overlap& o) {
  if (h.cut_body < 0 || r.steps_since_exact < 0 || r.steps_since_exact + 1 >= m.contact.overlap_refresh_steps)
    return false;
  const int a = h.a, b = h.b;
  const Quat turn_a = s.orientation[a] * r.orientation_a.conjugate();
  const Quat turn_b = s.orientation[b] * r.orientation_b.conjugate();
  const Vec3 ca = s.position[a] + s.orientation[a] * r.point_a;
  const Vec3 cb = s.position[b] + s.orientation[b] * r.point_b;
  // (the relative turn's rotation vector to first order, 2 x its
  // quaternion's vector part, of either sign of the quaternion)
  const Quat relative = turn_b * turn_a.conjugate();
  const Vec3 theta = (relative.w() < 0.0 ? -2.0 : 2.0) * relative.vec();
  const Quat back = turn_a.conjugate();
  const Vec3 d0 = back * (cb - ca), theta0 = back * theta;
  const double volume = r.volume - r.area_vector.dot(d0) - r.area_moment.dot(theta0);
  const double area = r.area_vector.norm();
  if (!(volume > 0.0) || c.normal_stiffness * volume > c.plastic_limit * area) return false;
  if (std::abs(volume - r.volume) > overlap_update_tolerance * r.volume) return false;
  const Vec3 shift0 = r.volume * d0 - r.translation_moment * d0 - r.rotation_moment * theta0;
  o.volume = volume;
  o.centroid = ca + turn_a * shift0 / volume;
  o.area_vector_a = turn_a * r.area_vector;
  o.area_moment_a = turn_a * r.area_moment;
  o.area = area;
  return true;
}

// Keeps overlap o, exact at this step, as a crushed pair's reference (or
// none: for an uncut pair, and when the pair crushes, as its cut moves).
void keep_reference(const State& s, const Overlap& o, const OverlapMoments& moments, bool yielded,
                    const ContactPair& h, ContactReference& r) {
  if (yielded || o.empty() || h.cut_body < 0) {
    r.steps_since_exact = -1;
    return;
  }
  r.steps_since_exact = 0;
  r.volume = o.volume;
  r.area_vector = o.area_vector_a;
  r.area_moment = o.area_moment_a;
  r.translation_moment = moments.translation;
  r.rotation_moment = moments.rotation;
  r.orientation_a = s.orientation[h.a];
  r.orientation_b = s.orientation[h.b];
  r.point_a = s.orientation[h.a].conjugate() * (o.centroid - s.position[h.a]);
  r.point_b = s.orientation[h.b].conjugate() * (o.centroid - s.position[h.b]);
}

// One live candidate k: its exact overlap, its provisional force
// (pair_force) and, when it yields, the crushed body's new cut (crush): into
// the pair's slot.
// yield_depth: the overlap depth at which the force law crushes (narrow_loop's).
void narrow_pair(const Model& m, const State& s, ContactWorkspace& cw, double yield_depth, std::int64_t k,
                 NarrowCounts& count) {
  const ContactCoefficients& c = cw.coeff;
  const double dt = m.dt;
  const ContactCandidate& cd = cw.candidates[k];
  ContactSlot& slot = cw.slot[k];
  const int a = cd.a, b = cd.b;
  const double margin = 1e-9 * std::max(1.0, m.radius[a] + m.radius[b]);
  const ConvexPolyhedron& wa = cw.world[a];
  const ConvexPolyhedron& wb = cw.world[b];
  const BoundingSphere &sa = cw.world_sphere[a], &sb = cw.world_sphere[b];
  if (cw.has_plane[k] && gap_along(wa, wb, cw.separating_plane[k].normal) > margin) {
    ++count.plane_rejects;
    forget_slot(cw, k);
    return;
  }
  // A pair that touched at the last step most likely still does: the
  // face-direction search would only cost time (intersect rejects apart
  // pairs by itself, with the same result).
  Vec3 dir;
  if (cw.history_of[k] < 0 && find_separating_direction(wa, wb, margin, dir)) {
    cw.separating_plane[k].normal = dir;
    cw.has_plane[k] = 1;
    ++count.plane_rejects;
    forget_slot(cw, k);
    return;
  }
  cw.has_plane[k] = 0;
  ++count.clipped;
  // The pair's history, updated in its slot (a rejected pair's slot
  // history is never read).
  ContactPair& h = slot.history;
  if (cw.history_of[k] >= 0) {
    h = s.contacts[cw.history_of[k]];
  } else {
    h = ContactPair{};
    h.a = a, h.b = b;
  }
  const bool refresh = m.contact.overlap_refresh_steps > 1;
  ContactReference& reference = slot.reference;
  if (refresh) {
    const bool kept = cw.history_of[k] >= 0 && s.contact_references.size() == s.contacts.size();
    reference = kept ? s.contact_references[cw.history_of[k]] : ContactReference{};
  }
  // The elastic overlap: with the crushed body's cut applied, if any.
  Overlap o;
  OverlapMoments moments;  // (summed only for references)
  bool only_crushed = false;  // the bodies overlap, but not beyond the cut
  const bool predicted = refresh && predicted_overlap(m, s, c, h, reference, o);
  if (predicted) {
    ++count.predicted;
  } else if (h.cut_body >= 0) {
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
      ++count.witnessed;
    } else {
      UncutOverlap uncut;
      o = intersect_cut(wa, wb, cut, cut_a, sa, sb, uncut, refresh ? &moments : nullptr);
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
          forget_slot(cw, k);
          return;  // apart: the cut is forgotten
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
      forget_slot(cw, k);
      return;
    }
  }
  const Vec3 ra = o.centroid - s.position[a], rb = o.centroid - s.position[b];
  const Vec3 vrel = only_crushed ? Vec3::Zero()
                          : Vec3((s.velocity[b] + s.angular_velocity[b].cross(rb)) -
                                 (s.velocity[a] + s.angular_velocity[a].cross(ra)));
  const double reduced = pair_reduced_mass(m, a, b);
  // Provisional force, with the dashpots at the lagged velocity, on a copy
  // of the history: contact_damping evaluates the pair again at the
  // step's mid-velocity estimate and makes the history's one update.
  // (Whether the pair crushes depends on its elastic part alone.)
  const double mu = pair_friction(m, c, a, b);
  ContactPair provisional = h;
  slot.result = pair_force(c, o, vrel, reduced, mu, dt, provisional);
  if (slot.result.yielded) crush(m, s, wa, wb, sa, sb, o, yield_depth, h);
  if (predicted) ++reference.steps_since_exact;
  else if (refresh) keep_reference(s, o, moments, slot.result.yielded, h, reference);
  slot.overlap = o;
  slot.active = 1;
  cw.slot_active[k] = 1;
  ++count.touching;
  slot.point = only_crushed ? Vec3(0.5 * (s.position[a] + s.position[b])) : o.centroid;
  slot.arm_a = slot.point - s.position[a];
  slot.arm_b = slot.point - s.position[b];
  slot.relative_velocity = vrel;
  slot.force_b = slot.result.force_b;
  slot.torque_a = slot.arm_a.cross(-slot.force_b);
  slot.torque_b = slot.arm_b.cross(slot.force_b);
}

// narrow_pair for every live candidate, each thread over its own share.
void narrow_loop(const Model& m, const State& s, ContactWorkspace& cw) {
  const ContactCoefficients& c = cw.coeff;
  const double yield_depth = c.normal_stiffness > 0.0 ? c.plastic_limit / c.normal_stiffness : 0.0;
  const std::int64_t nlive = static_cast<std::int64_t>(cw.live_order.size());
  std::vector<ShareLocal<NarrowCounts>> counts(cw.shares);
  // What a later pair will read: body b's vertices (every live pair's
  // first test) and, for a pair that touched at the last step (it will most
  // likely be clipped), its slot, its history and body b's planes. (Body a
  // is mostly the previous pair's: the pairs are in candidate order.)
  auto prefetch_pair = [&](std::int64_t k) {
    const ConvexPolyhedron& wb = cw.world[cw.candidates[k].b];
    prefetch_bytes(wb.vertices.data(), wb.vertices.size() * sizeof(Vec3));
    if (cw.history_of[k] < 0) return;
    prefetch_bytes(&cw.slot[k], sizeof(ContactSlot));
    prefetch_bytes(&s.contacts[cw.history_of[k]], sizeof(ContactPair));
    prefetch_bytes(wb.planes.data(), wb.planes.size() * sizeof(Plane));
  };
  for_each_live_by_share_ahead(cw, nlive > parallel_pair_threshold, prefetch_pair, [&](int share, std::int64_t k) {
    narrow_pair(m, s, cw, yield_depth, k, counts[share].value);
  });
  for (const ShareLocal<NarrowCounts>& share : counts) {
    cw.plane_rejects += share.value.plane_rejects;
    cw.clipped += share.value.clipped;
    cw.touching += share.value.touching;
    cw.witnessed += share.value.witnessed;
    cw.predicted += share.value.predicted;
  }
}

}  // namespace

// The active slots per body, in candidate order (ContactWorkspace::body_pairs),
// and all of them (active_pairs).
// After the narrow loop every candidate's slot_active is exact (each was
// either forgotten or made active), so the large slots are not read here.
void index_active_pairs(const Model& m, ContactWorkspace& cw) {
  const int n = m.body_count();
  cw.body_pair_start.assign(n + 1, 0);
  const std::int64_t ncand = static_cast<std::int64_t>(cw.candidates.size());
  for (std::int64_t k = 0; k < ncand; ++k) {
    if (!cw.slot_active[k]) continue;
    const ContactCandidate& cd = cw.candidates[k];
    if (cd.a >= n || cd.b >= n) continue;
    ++cw.body_pair_start[cd.a + 1];
    ++cw.body_pair_start[cd.b + 1];
  }
  for (int i = 0; i < n; ++i) cw.body_pair_start[i + 1] += cw.body_pair_start[i];
  cw.body_pairs.resize(cw.body_pair_start[n]);
  std::vector<std::int32_t>& next = cw.body_pair_fill;
  next.assign(cw.body_pair_start.begin(), cw.body_pair_start.end() - 1);
  cw.active_pairs.clear();
  for (std::int64_t k = 0; k < ncand; ++k) {
    if (!cw.slot_active[k]) continue;
    cw.active_pairs.push_back(k);
    const ContactCandidate& cd = cw.candidates[k];
    if (cd.a >= n || cd.b >= n) continue;
    cw.body_pairs[next[cd.a]++] = k;
    cw.body_pairs[next[cd.b]++] = k;
  }
}

void contact_forces(const Model& m, State& s, Workspace& w) {
  if (!m.switches.contact) {
    s.structure_force.assign(m.structures.size(), Vec3::Zero());
    s.structure_moment.assign(m.structures.size(), Vec3::Zero());
    s.contacts.clear();
    s.contact_references.clear();
    s.energy.contact_elastic = 0.0;
    return;
  }
  ContactWorkspace& cw = w.contact;
  match_histories(s, cw);
  if (cw.slot_active.size() != cw.slot.size()) cw.slot_active.assign(cw.slot.size(), 1);
  cull_candidates(m, s, cw);
  order_live_candidates(cw);
  narrow_loop(m, s, cw);
  index_active_pairs(m, cw);
}

}  // namespace ice
