// Contact damping at the step's time level (docs/theory.md, "Time step"
// and "Contact"). The leapfrog's velocities are half a step behind the
// forces, and a dashpot fed the lagged velocity shortens the stable step
// by sqrt(1 + zeta^2) - zeta (0.5 at zeta = 0.75); in a stack of flat
// contacts, whose top eigenvalue approaches 4 k_n A / m, that put the limit
// below the validation case's 1e-4 s. Taken at the mid-step velocity
// u_mid = (u(t - dt/2) + u(t + dt/2)) / 2 the damping no longer shortens
// the step (2 / omega, as without damping). u_mid solves
//   (M + dt/2 C) u_mid = M u(t - dt/2) + dt/2 (F - C u(t - dt/2)),
// F the forces of the step with the lagged damping, C the contacts' normal
// dashpots. One block-Jacobi sweep (per body: its mass and inertia plus
// its own share of C, 6 x 6) from the lagged velocities gives
//   u_mid = u(t - dt/2) + dt/2 D^-1 F,  D = M + dt/2 sum_c c_c g_c g_c^T,
// and every pair is then evaluated once more with u_mid. In a stack of n
// blocks this keeps the limit at the undamped chain bound 1 / sqrt(k_n A / m)
// (1.6e-4 s for the case's 1 422-element hexagons) for every n.
// The final forces replace the provisional ones; the pair histories are
// updated here, and the loads on structures and the stored contact energy
// are taken from the final forces, all in candidate order. The chatter
// watch (a diagnostic) also lives here.
#include <algorithm>
#include <cmath>

#include "contact/body_damping.hpp"
#include "contact/contact.hpp"
#include "contact/thread_shares.hpp"
#include "util/prefetch.hpp"
#include "ice/workspace.hpp"

namespace ice {

namespace {

// Velocity at a point of body i (arm from its centroid) from its mid velocities.
Vec3 point_velocity(const ContactWorkspace& cw, int i, const Vec3& arm) {
  return cw.mid_velocity[i] + cw.mid_angular_velocity[i].cross(arm);
}

// The mid-step velocity estimate of every body (fixed: 0; driven: its
// prescribed velocity; dynamic: one block-Jacobi sweep).
void estimate_mid_velocities(const Model& m, const State& s, Workspace& w) {
  ContactWorkspace& cw = w.contact;
  const int n = m.body_count();
  const double dt = m.dt;
  cw.mid_velocity.resize(n);
  cw.mid_angular_velocity.resize(n);
  cw.damped_body.assign(n, 0);
  const ContactCoefficients& c = cw.coeff;
  const bool indexed = cw.body_pair_start.size() == static_cast<std::size_t>(n) + 1;
  for_each_body_by_share(cw, n > parallel_threshold, [&](int i) {
    if (m.kind[i] != BodyKind::dynamic) {
      cw.mid_velocity[i] = m.kind[i] == BodyKind::driven ? s.velocity[i] : Vec3::Zero();
      cw.mid_angular_velocity[i].setZero();
      return;
    }
    // The body's own share of its pairs' dashpots, in candidate order.
    BodyDamping D;
    const int first = indexed ? cw.body_pair_start[i] : 0, last = indexed ? cw.body_pair_start[i + 1] : 0;
    for (int e = first; e < last; ++e) {
      const std::int64_t k = cw.body_pairs[e];
      const ContactSlot& slot = cw.slot[k];
      if (!(slot.overlap.area > 0.0) || !(slot.overlap.volume > 0.0)) continue;
      const int a = cw.candidates[k].a, b = cw.candidates[k].b;
      const double cn = normal_damping_coefficient(c, slot.overlap.area, pair_reduced_mass(m, a, b));
      const Vec3 normal = slot.overlap.area_vector_a / slot.overlap.area;
      const Vec3 moment_arm = (i == a ? slot.arm_a : slot.arm_b).cross(normal);
      const double g[6] = {normal.x(), normal.y(), normal.z(), moment_arm.x(), moment_arm.y(), moment_arm.z()};
      // (the sign of g drops out of g g^T)
      if (!cw.damped_body[i]) {
        D.set_zero();
        cw.damped_body[i] = 1;
      }
      D.add_outer(g, 0.5 * dt * cn);
    }
    const Mat3& R = w.rotation[i];  // (the drive stage's; contact_pipeline makes its own)
    if (!cw.damped_body[i]) {
      cw.mid_velocity[i] = s.velocity[i] + (0.5 * dt * m.inv_mass[i]) * w.force[i];
      cw.mid_angular_velocity[i] =
          s.angular_velocity[i] + 0.5 * dt * (R * (m.inv_inertia[i] * (R.transpose() * w.torque[i])));
      return;
    }
    const Mat3 inertia = R * m.inertia[i] * R.transpose();
    for (int r = 0; r < 3; ++r) {
      D.at(r, r) += m.mass[i];
      for (int c = 0; c <= r; ++c) D.at(3 + r, 3 + c) += inertia(r, c);
    }
    const double half_dt = 0.5 * dt;
    const double f[6] = {half_dt * w.force[i].x(),  half_dt * w.force[i].y(),  half_dt * w.force[i].z(),
                         half_dt * w.torque[i].x(), half_dt * w.torque[i].y(), half_dt * w.torque[i].z()};
    double du[6];
    solve_body_damping(D, f, du);
    cw.mid_velocity[i] = s.velocity[i] + Vec3(du[0], du[1], du[2]);
    cw.mid_angular_velocity[i] = s.angular_velocity[i] + Vec3(du[3], du[4], du[5]);
  });
}

// Updates the pair's chatter watch from its (lagged) normal relative speed;
// true when it chatters.
bool watch_chatter(ContactSlot& slot) {
  const double area = slot.overlap.area;
  const double vn = area > 0.0 ? slot.relative_velocity.dot(slot.overlap.area_vector_a) / area : 0.0;
  const bool flipped = std::abs(vn) > chatter_speed_floor && vn * slot.chatter_speed < 0.0;
  slot.chatter_flips = flipped ? static_cast<std::uint8_t>(std::min(slot.chatter_flips + 1, 255)) : 0;
  slot.chatter_speed = static_cast<float>(vn);
  return slot.chatter_flips >= chatter_flip_steps;
}

// The pair histories, loads on structures and the stored contact energy
// from the final forces, in candidate order (ContactWorkspace::active_pairs).
void store_pairs_and_structure_loads(const Model& m, State& s, ContactWorkspace& cw) {
  const std::size_t nstruct = m.structures.size();
  s.structure_force.assign(nstruct, Vec3::Zero());
  s.structure_moment.assign(nstruct, Vec3::Zero());
  const int n = m.body_count();
  const std::int64_t nactive = static_cast<std::int64_t>(cw.active_pairs.size());
  // The histories and stored energies copied in parallel, summed and loaded
  // onto the structures serially (the few pairs with a structure body).
  s.contacts.resize(nactive);
  const bool references = m.contact.overlap_refresh_steps > 1;
  s.contact_references.resize(references ? nactive : 0);
  cw.pair_energy.resize(nactive);
#pragma omp parallel for schedule(static) if (nactive > parallel_pair_threshold)
  for (std::int64_t r = 0; r < nactive; ++r) {
    const ContactSlot& slot = cw.slot[cw.active_pairs[r]];
    s.contacts[r] = slot.history;
    if (references) s.contact_references[r] = slot.reference;
    cw.pair_energy[r].stored = slot.result.stored;
  }
  double stored = 0.0;
  for (std::int64_t r = 0; r < nactive; ++r) stored += cw.pair_energy[r].stored;
  s.energy.contact_elastic = stored;
  if (m.structure_of.size() != static_cast<std::size_t>(n)) return;
  for (const std::int64_t k : cw.active_pairs) {
    const ContactCandidate& cd = cw.candidates[k];
    const int sa = m.structure_of[cd.a], sb = m.structure_of[cd.b];
    const bool on_a = sa >= 0 && sa < static_cast<int>(nstruct), on_b = sb >= 0 && sb < static_cast<int>(nstruct);
    if (!on_a && !on_b) continue;
    const ContactSlot& slot = cw.slot[k];
    if (on_a) {
      s.structure_force[sa] -= slot.force_b;
      s.structure_moment[sa] += slot.point.cross(-slot.force_b);
    }
    if (on_b) {
      s.structure_force[sb] += slot.force_b;
      s.structure_moment[sb] += slot.point.cross(slot.force_b);
    }
  }
}

}  // namespace

void contact_pipeline(const Model& m, State& s, Workspace& w) {
  contact_forces(m, s, w);
  if (!m.switches.contact) return;
  const std::size_t n = static_cast<std::size_t>(m.body_count());
  w.force.assign(n, Vec3::Zero());
  w.torque.assign(n, Vec3::Zero());
  w.rotation.resize(n);
  for (std::size_t i = 0; i < n; ++i) w.rotation[i] = s.orientation[i].toRotationMatrix();
  w.contact.force_without_contacts = w.force;
  w.contact.torque_without_contacts = w.torque;
  gather_contacts(m, s, w);
  contact_damping(m, s, w);
}

void contact_damping(const Model& m, State& s, Workspace& w) {
  ContactWorkspace& cw = w.contact;
  estimate_mid_velocities(m, s, w);
  const ContactCoefficients& c = cw.coeff;
  const double dt = m.dt;
  const std::int64_t nlive = static_cast<std::int64_t>(cw.live_order.size());
  std::vector<ShareLocal<std::int64_t>> chattering_of(cw.shares);
  auto prefetch_slot = [&](std::int64_t k) {
    if (cw.slot_active[k]) prefetch_bytes(&cw.slot[k], sizeof(ContactSlot));
  };
  for_each_live_by_share_ahead(cw, nlive > parallel_pair_threshold, prefetch_slot, [&](int share, std::int64_t k) {
    if (!cw.slot_active[k]) return;
    ContactSlot& slot = cw.slot[k];
    chattering_of[share].value += watch_chatter(slot);
    const int a = cw.candidates[k].a, b = cw.candidates[k].b;
    const Vec3 damping_velocity = slot.overlap.area > 0.0
                                      ? Vec3(point_velocity(cw, b, slot.arm_b) - point_velocity(cw, a, slot.arm_a))
                                      : Vec3::Zero();
    slot.result = pair_force(c, slot.overlap, slot.relative_velocity, damping_velocity, pair_reduced_mass(m, a, b),
                             pair_friction(m, c, a, b), dt, slot.history);
    slot.force_b = slot.result.force_b;
    slot.torque_a = slot.arm_a.cross(-slot.force_b);
    slot.torque_b = slot.arm_b.cross(slot.force_b);
  });
  std::int64_t chattering = 0;
  for (const ShareLocal<std::int64_t>& share : chattering_of) chattering += share.value;
  cw.chattering_pairs = chattering;
  cw.most_chattering_pairs = std::max(cw.most_chattering_pairs, chattering);
  // The bodies' forces with the final contact forces in place of the
  // provisional ones.
  w.force = cw.force_without_contacts;
  w.torque = cw.torque_without_contacts;
  gather_contacts(m, s, w);
  store_pairs_and_structure_loads(m, s, cw);
  cw.energy_pending = true;
}

}  // namespace ice
