// Timoshenko cantilever: a chain of rigid elements joined by beams, the root
// element fixed, a tip load ramped on smoothly. The static tip deflection
// must match P L^3/(3EI) + P L/(kappa G A) (docs/theory.md, "Reference values for verification"): the
// beam between two element centroids is the exact two-node Timoshenko
// element, so only the dynamics and the co-rotational nonlinearity differ.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/lattice.hpp"

using namespace ice;

namespace {

struct CantileverResult {
  double simulated, analytic, bending_only;
};

CantileverResult cantilever(int n, double dx, double b, double h) {
  Model m = test::bare_model(false, false, false);
  const auto ids = test::add_chain(m, n, dx, b, h, 930.0, 0.0, 0.0, BodyKind::fixed);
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
  m.dt = recommended_time_step(m);
  State st = initial_state(m);
  Workspace w;
  st.external_force.assign(m.body_count(), Vec3::Zero());
  const int tip = ids.back();
  const auto steps = static_cast<long>(std::ceil(1.1 * ramp / m.dt));
  for (long k = 0; k < steps; ++k) {
    st.external_force[tip] = Vec3(0.0, 0.0, -P * test::smooth_ramp(st.time, ramp));
    step(m, st, w);
  }
  const double deflection = m.initial_position[tip].z() - st.position[tip].z();
  return {deflection, P * unit, P * L * L * L / (3.0 * E * I)};
}

}  // namespace

TEST_CASE("Timoshenko cantilever, slender: tip deflection within 0.5 %", "[verification][beam]") {
  const auto r = cantilever(21, 0.05, 0.1, 0.045);  // L = 1 m, L/h = 22
  INFO("simulated " << r.simulated << " m, analytic " << r.analytic << " m");
  CHECK(std::abs(r.simulated / r.analytic - 1.0) < 0.005);
}

TEST_CASE("Timoshenko cantilever, stubby: tip deflection within 0.5 %, shear term matters", "[verification][beam]") {
  const auto r = cantilever(5, 0.03, 0.1, 0.045);  // L = 0.12 m, L/h = 2.7
  INFO("simulated " << r.simulated << " m, analytic " << r.analytic << " m, bending only " << r.bending_only);
  CHECK(std::abs(r.simulated / r.analytic - 1.0) < 0.005);
  CHECK(std::abs(r.bending_only / r.analytic - 1.0) > 0.05);  // the shear term is not negligible here
}
