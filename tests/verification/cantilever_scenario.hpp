// Timoshenko cantilever (cantilever_test.cpp; the run time against error
// sweep, tests/bench/bench_runtime_error.cpp): a chain of rigid elements
// joined by beams, the root element fixed, a tip load ramped on smoothly to
// a deflection of L/2000; the static tip deflection against
// P L^3/(3EI) + P L/(kappa G A) (docs/theory.md, "Reference values for
// verification").
#pragma once
#include <cmath>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/lattice.hpp"

namespace ice::test {

struct CantileverResult {
  double simulated, analytic, bending_only;
  long steps;
  double dt;  // [s]
};

// n elements dx long (L = (n - 1) dx between the root's and the tip's
// centroids), section b x h; time step dt_fraction x the stable limit.
inline CantileverResult cantilever(int n, double dx, double b, double h,
                                   double dt_fraction = time_step_safety_factor) {
  Model m = bare_model(false, false, false);
  const auto ids = add_chain(m, n, dx, b, h, 930.0, 0.0, 0.0, BodyKind::fixed);
  finalize(m);
  const double L = (n - 1) * dx;
  const BeamSection s = rectangular_section(b, h, dx);
  const double E = m.beam_material.youngs_modulus;
  const double G = E / (2.0 * (1.0 + m.beam_material.poisson_ratio));
  const double I = s.i_out;
  // Load for a deflection of L/2000 (small deflection theory).
  const double unit = L * L * L / (3.0 * E * I) + L / (s.kappa * G * s.area);
  const double P = (L / 2000.0) / unit;
  // Quasi-static: ramp over 10 periods of the first bending mode.
  const double mu = 930.0 * b * h;
  const double omega1 = 3.516 * std::sqrt(E * I / (mu * L * L * L * L));
  const double ramp = 10.0 * 2.0 * pi / omega1;
  m.dt = dt_fraction * stable_time_step(m);
  State st = initial_state(m);
  Workspace w;
  st.external_force.assign(m.body_count(), Vec3::Zero());
  const int tip = ids.back();
  const auto steps = static_cast<long>(std::ceil(1.1 * ramp / m.dt));
  for (long k = 0; k < steps; ++k) {
    st.external_force[tip] = Vec3(0.0, 0.0, -P * smooth_ramp(st.time, ramp));
    step(m, st, w);
  }
  const double deflection = m.initial_position[tip].z() - st.position[tip].z();
  return {deflection, P * unit, P * L * L * L / (3.0 * E * I), steps, m.dt};
}

}  // namespace ice::test
