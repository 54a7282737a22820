// Failed beams: cohesive links with linear softening (docs/theory.md,
// "Failure and cohesive softening"). A link starts rigid (it carries the
// beam's force at failure: damage D = 0) and softens with its largest
// normalised opening r = sqrt(U_open / U_f) (U_open = 1/2 d^T K d without
// the energy of axial shortening: the undamaged beam energy of the current
// opening and sliding, U_f its value at failure):
//   D(r) = 1 - (n_f - r) / (r (n_f - 1)),   n_f = G_f b h / U_f,
// so the force norm falls linearly to zero at r = n_f and the work to break
// a link loaded in a fixed direction is U_f n_f = G_f b h. Damage never
// heals; at r >= n_f the link is removed (BondState::broken).
// Crack closure: a link pushed closed (axial shortening u < 0) carries its
// axial force at the undamaged stiffness, and shortening drives no damage,
// as the joint elements of combined finite-discrete element codes do (they
// soften in opening and sliding only). Contact between the two elements
// stays off while the link exists, so compression is never counted twice.
// State::cohesive[k] = {U_f [J], n_f [-], r_max [-], 0, 0, 0}.
#include <algorithm>
#include <cmath>

#include "ice/workspace.hpp"
#include "physics/beam_kinematics.hpp"
#include "util/parallel.hpp"

namespace ice {

void cohesive_links(const Model& m, State& s, Workspace& w) {
  const int nb = m.beam_count();
#pragma omp parallel for schedule(static) if (nb > parallel_threshold)
  for (int k = 0; k < nb; ++k) {
    if (s.bond[k] == BondState::intact) continue;
    if (s.bond[k] == BondState::broken) {
      w.beam_slot[k] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      w.beam_damping_slot[k] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      w.beam_energy[k] = 0.0;
      w.beam_fracture[k] = 0.0;
      continue;
    }
    const BeamCoefficients& c = m.beam_coef[k];
    const auto [a, b] = m.beam_ends[k];
    const BeamDeformation d = beam_deformation(c, w.rotation[a], w.rotation[b], s.position[a], s.position[b],
                                               s.velocity[a], s.velocity[b], s.angular_velocity[a],
                                               s.angular_velocity[b]);
    auto& coh = s.cohesive[k];
    const double U_f = coh[0], n_f = coh[1];
    const BeamGeneralisedForce ge = beam_stiffness_times(c, d.u, d.theta_a, d.theta_b);
    const double U0 = 0.5 * (ge.N * d.u + ge.g_a.dot(d.theta_a) + ge.g_b.dot(d.theta_b));
    const double U_closing = d.u < 0.0 ? 0.5 * ge.N * d.u : 0.0;  // axial shortening: carried, never softened
    const double U_open = U0 - U_closing;
    const double r = U_f > 0.0 ? std::sqrt(std::max(0.0, U_open) / U_f) : INFINITY;
    coh[2] = std::max(coh[2], r);
    const double D_old = s.damage[k];
    if (!(coh[2] < n_f)) {  // fully open: removed, the rest of its energy dissipated
      s.bond[k] = BondState::broken;
      s.damage[k] = 1.0;
      w.beam_fracture[k] = (1.0 - D_old) * U_open + U_closing;
      w.beam_slot[k] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      w.beam_damping_slot[k] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      w.beam_energy[k] = 0.0;
      continue;
    }
    const double rm = coh[2];
    const double D = std::clamp(1.0 - (n_f - rm) / (rm * (n_f - 1.0)), D_old, 1.0);
    s.damage[k] = D;
    w.beam_fracture[k] = (D - D_old) * U_open;
    const double keep = 1.0 - D;
    const double keep_axial = d.u < 0.0 ? 1.0 : keep;
    const double beta = c.damping_time;
    const BeamGeneralisedForce gd = beam_stiffness_times(c, keep_axial * beta * d.u_dot, keep * beta * d.theta_a_dot,
                                                         keep * beta * d.theta_b_dot);
    BeamGeneralisedForce g;
    g.N = keep_axial * ge.N + gd.N;
    g.g_a = keep * ge.g_a + gd.g_a;
    g.g_b = keep * ge.g_b + gd.g_b;
    const BeamBodyForces f = beam_body_forces(d, g);
    const BeamBodyForces fd = beam_body_forces(d, gd);
    w.beam_slot[k] = {f.force_b, f.torque_a, f.torque_b};
    w.beam_damping_slot[k] = {fd.force_b, fd.torque_a, fd.torque_b};
    w.beam_energy[k] = keep * U_open + U_closing;
  }
}

}  // namespace ice
