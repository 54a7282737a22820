// The energy ledger (docs/theory.md, "Energy ledger"). Stored terms are
// current values (potentials relative to t = 0), dissipated and input terms
// are cumulative. The integrator is a leapfrog (s.velocity holds half-step
// velocities), so every term is taken at the time level t_n of this step's
// forces: potentials at the positions before the update, kinetic energy and
// the powers of all forces with the mean of the velocities before and after
// the update. This makes the ledger consistent with the integrator to
// O(dt^2) (no drift). Body and beam sums run in fixed chunks (partial sums
// in parallel, then the chunks in order), the same bits for any thread count.
#include <algorithm>
#include <array>
#include <vector>

#include "contact/contact.hpp"
#include "ice/workspace.hpp"

namespace ice {

void record_energy(const Model& m, State& s, Workspace& w) {
  EnergyLedger& e = s.energy;
  const int n = m.body_count();
  const double dt = m.dt;
  const bool water = m.switches.water && m.water.enabled;
  const bool has_external = !s.external_force.empty(), has_external_torque = !s.external_torque.empty();
  // Body sums in fixed chunks, like the beam sums below.
  constexpr int body_chunk = 4096;
  const int body_chunks = (n + body_chunk - 1) / body_chunk;
  std::vector<std::array<double, 6>> body_part(body_chunks);
#pragma omp parallel for schedule(static) if (body_chunks > 1)
  for (int c = 0; c < body_chunks; ++c) {
    double kinetic = 0.0, gravity = 0.0, buoyancy = 0.0, drag = 0.0, driven = 0.0, external = 0.0;
    const int end = std::min(n, (c + 1) * body_chunk);
    for (int i = c * body_chunk; i < end; ++i) {
      kinetic += w.kinetic[i];
      if (m.kind[i] == BodyKind::dynamic) {
        gravity += w.gravity_potential[i];
        if (water) {
          buoyancy += w.buoyancy_potential[i];
          drag -= dt * (w.drag_force[i].dot(w.velocity_mid[i]) + w.drag_torque[i].dot(w.angular_velocity_mid[i]));
        }
        if (has_external) external += dt * s.external_force[i].dot(w.velocity_mid[i]);
        if (has_external_torque) external += dt * s.external_torque[i].dot(w.angular_velocity_mid[i]);
      } else if (m.kind[i] == BodyKind::driven) {
        // The boundary holds the body's velocity against the forces on it.
        driven -= dt * w.force[i].dot(m.drive_velocity);
      }
    }
    body_part[c] = {kinetic, gravity, buoyancy, drag, driven, external};
  }
  double kinetic = 0.0, gravity = 0.0, buoyancy = 0.0, drag = 0.0, driven = 0.0, external = 0.0;
  for (const auto& p : body_part)
    kinetic += p[0], gravity += p[1], buoyancy += p[2], drag += p[3], driven += p[4], external += p[5];
  e.kinetic = kinetic;
  e.gravity_potential = m.switches.gravity ? gravity : 0.0;
  e.buoyancy_potential = water ? buoyancy - m.initial_buoyancy_potential : 0.0;
  e.drag += drag;
  e.driven_work += driven;
  e.external_work += external;

  // Beam sums in fixed chunks (partial sums in parallel, then the chunks in
  // order): the same bits for any thread count.
  const int nb = m.beam_count();
  constexpr int chunk = 4096;
  const int chunks = (nb + chunk - 1) / chunk;
  std::vector<std::array<double, 4>> part(chunks);
#pragma omp parallel for schedule(static) if (chunks > 1)
  for (int c = 0; c < chunks; ++c) {
    double el = 0.0, coh = 0.0, damp = 0.0, frac = 0.0;
    const int end = std::min(nb, (c + 1) * chunk);
    for (int k = c * chunk; k < end; ++k) {
      if (s.bond[k] == BondState::broken && w.beam_fracture[k] == 0.0) continue;
      const auto [a, b] = m.beam_ends[k];
      const auto& d = w.beam_damping_slot[k];
      damp -= dt * (d[0].dot(w.velocity_mid[b] - w.velocity_mid[a]) + d[1].dot(w.angular_velocity_mid[a]) +
                    d[2].dot(w.angular_velocity_mid[b]));
      if (s.bond[k] == BondState::intact)
        el += w.beam_energy[k];
      else
        coh += w.beam_energy[k];
      frac += w.beam_fracture[k];
    }
    part[c] = {el, coh, damp, frac};
  }
  double beam_elastic = 0.0, cohesive_elastic = 0.0, damping = 0.0, fracture = 0.0;
  for (const auto& p : part) beam_elastic += p[0], cohesive_elastic += p[1], damping += p[2], fracture += p[3];
  e.beam_elastic = beam_elastic;
  e.cohesive_elastic = cohesive_elastic;
  e.beam_damping += damping;
  e.fracture += fracture;
  s.broken_beams += w.failures_this_step;
  // The contact dissipation of this step, with the same mid-step velocities.
  if (m.switches.contact) record_contact_energy(m, s, w);

  const double stored = e.kinetic + e.gravity_potential + e.buoyancy_potential + e.beam_elastic +
                        e.cohesive_elastic + e.contact_elastic;
  const double dissipated = e.beam_damping + e.fracture + e.drag + e.contact_damping + e.contact_plastic + e.friction;
  e.residual = e.driven_work + e.external_work - (stored + dissipated);
}

}  // namespace ice
