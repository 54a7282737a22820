// Intact beams: 3D co-rotational elastic-viscous Timoshenko beams between
// element centroids, and the failure check at both end sections
// (docs/theory.md, "Beams" and "Failure and cohesive softening").
#include "ice/workspace.hpp"
#include "physics/beam_kinematics.hpp"
#include "util/parallel.hpp"

namespace ice {

void beam_forces(const Model& m, State& s, Workspace& w) {
  const int nb = m.beam_count();
  const bool fracture = m.switches.fracture;
  const FailureCriterion criterion = m.failure_criterion ? m.failure_criterion : &mixed_mode_failure;
  std::int64_t failures = 0;
  // The threads split the intact beams, not all beams: the broken ones lie
  // together at the ice edge, so halves of all beams would give one thread
  // the broken front and the other the intact sheet behind it.
  std::vector<std::int32_t>& intact = w.intact_beams;
  intact.clear();
  for (int k = 0; k < nb; ++k)
    if (s.bond[k] == BondState::intact) intact.push_back(k);
  const int ni = static_cast<int>(intact.size());
#pragma omp parallel for schedule(static) reduction(+ : failures) if (ni > parallel_threshold)
  for (int i = 0; i < ni; ++i) {
    const int k = intact[i];
    const BeamCoefficients& c = m.beam_coef[k];
    const auto [a, b] = m.beam_ends[k];
    const BeamDeformation d = beam_deformation(c, w.rotation[a], w.rotation[b], s.position[a], s.position[b],
                                               s.velocity[a], s.velocity[b], s.angular_velocity[a],
                                               s.angular_velocity[b]);
    const double beta = c.damping_time;
    const BeamGeneralisedForce ge = beam_stiffness_times(c, d.u, d.theta_a, d.theta_b);
    const BeamGeneralisedForce gd =
        beam_stiffness_times(c, beta * d.u_dot, beta * d.theta_a_dot, beta * d.theta_b_dot);
    BeamGeneralisedForce g;
    g.N = ge.N + gd.N;
    g.g_a = ge.g_a + gd.g_a;
    g.g_b = ge.g_b + gd.g_b;
    const BeamBodyForces f = beam_body_forces(d, g);
    const BeamBodyForces fd = beam_body_forces(d, gd);
    w.beam_slot[k] = {f.force_b, f.torque_a, f.torque_b};
    w.beam_damping_slot[k] = {fd.force_b, fd.torque_a, fd.torque_b};
    const double energy = 0.5 * (ge.N * d.u + ge.g_a.dot(d.theta_a) + ge.g_b.dot(d.theta_b));
    w.beam_energy[k] = energy;
    w.beam_fracture[k] = 0.0;
    if (fracture) {
      SectionStress end_a, end_b;
      beam_section_stresses(c, d, g, end_a, end_b);
      if (criterion(end_a, m.beam_material) >= 1.0 || criterion(end_b, m.beam_material) >= 1.0) {
        // Replaced by a cohesive link that starts rigid: it carries this
        // force and softens from here (cohesive.cpp). U_f is the energy of
        // opening and sliding alone: axial shortening is carried, never
        // softened.
        const double opening = d.u < 0.0 ? energy - 0.5 * ge.N * d.u : energy;
        s.bond[k] = BondState::cohesive;
        auto& coh = s.cohesive[k];
        coh = {};
        coh[0] = opening;                                            // U_f
        coh[1] = opening > 0.0 ? c.fracture_energy / opening : 1.0;  // n_f = G_f b h / U_f
        coh[2] = 1.0;                                      // r_max
        ++failures;
      }
    }
  }
  w.failures_this_step = failures;
}

}  // namespace ice
