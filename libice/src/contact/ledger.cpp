// Contact terms of the energy ledger (docs/theory.md, "Energy ledger"):
// dissipation from the work the integrator really did with each pair's
// force, using the mean of the velocities before and after the step, less
// what the pair's springs stored:
//   damping  += (f_n - f_el) (-v_n) dt - f_t,dashpot . v_t dt
//   plastic  += f_el (-v_n) dt - dE_el        in steps where the pair crushed
//                                             (and the step after: the cut moved)
//   friction += -(f_t - f_t,dashpot) . v_t dt - dU_t
// so the ledger closes by construction; in elastic steps the small
// mismatch between f_el (-v_n) dt and dE_el is integration error and stays
// in the residual.
#include "contact/contact.hpp"
#include "util/parallel.hpp"

namespace ice {

void book_contact_energy(const Model& m, State& s, ContactWorkspace& cw, const std::vector<Vec3>& velocity,
                         const std::vector<Vec3>& angular_velocity, bool velocities_are_mid) {
  if (!cw.energy_pending) return;
  cw.energy_pending = false;
  const std::size_t nb = std::min(velocity.size(), angular_velocity.size());
  const double dt = m.dt;
  // (the pairs made active by the contact_forces call that left the energy
  // pending: per pair in parallel, summed in candidate order)
  const std::int64_t nactive = static_cast<std::int64_t>(cw.active_pairs.size());
  cw.pair_energy.resize(nactive);
#pragma omp parallel for schedule(static) if (nactive > parallel_pair_threshold)
  for (std::int64_t i = 0; i < nactive; ++i) {
    const std::int64_t k = cw.active_pairs[i];
    const ContactSlot& slot = cw.slot[k];
    ContactWorkspace::PairEnergy& e = cw.pair_energy[i];
    e.damping = e.plastic = e.friction = 0.0;
    e.plastic_step = false;
    const std::size_t a = cw.candidates[k].a, b = cw.candidates[k].b;
    if (!slot.active || a >= nb || b >= nb) continue;
    Vec3 vrel = (velocity[b] + angular_velocity[b].cross(slot.arm_b)) - (velocity[a] + angular_velocity[a].cross(slot.arm_a));
    if (!velocities_are_mid) vrel = 0.5 * (vrel + slot.relative_velocity);
    const PairForce& r = slot.result;
    const double vn = vrel.dot(r.normal_dir);
    const Vec3 vt = vrel - vn * r.normal_dir;
    e.damping = (r.normal - r.elastic) * (-vn) * dt - r.tangential_damping.dot(vt) * dt;
    e.plastic_step = r.plastic_step;
    if (r.plastic_step) e.plastic = r.elastic * (-vn) * dt - r.elastic_energy_change;
    e.friction = -(r.tangential - r.tangential_damping).dot(vt) * dt - r.spring_energy_change;
  }
  double damping = 0.0, plastic = 0.0, friction = 0.0;
  for (const ContactWorkspace::PairEnergy& e : cw.pair_energy) {
    damping += e.damping;
    if (e.plastic_step) plastic += e.plastic;
    friction += e.friction;
  }
  s.energy.contact_damping += damping;
  s.energy.contact_plastic += plastic;
  s.energy.friction += friction;
}

void record_contact_energy(const Model& m, State& s, Workspace& w) {
  if (!m.switches.contact) return;
  book_contact_energy(m, s, w.contact, w.velocity_mid, w.angular_velocity_mid, true);
}

void book_pending_contact_energy(const Model& m, State& s, Workspace& w) {
  ContactWorkspace& cw = w.contact;
  if (cw.energy_pending) book_contact_energy(m, s, cw, s.velocity, s.angular_velocity, false);
}

}  // namespace ice
