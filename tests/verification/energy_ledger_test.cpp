// Energy ledger: a floating sheet whose far edge is driven down into the
// water until it cracks. The residual (input work - stored change -
// dissipated) must stay below 1 % of the input work (docs/theory.md,
// "Energy ledger"). Contact off (separate issue).
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/lattice.hpp"

using namespace ice;

TEST_CASE("Energy ledger closes in a driven floating sheet with fracture", "[verification][ledger]") {
  const double h = 0.045, dx = 3 * h, rho_i = 930.0;
  Model m = test::bare_model(true, true, true);
  test::add_grid(m, 12, 4, dx, h, rho_i, -rho_i / 1000.0 * h, 1);
  m.drive_velocity = Vec3(0.0, 0.0, -0.05);
  finalize(m);
  m.dt = recommended_time_step(m);
  State s = initial_state(m);
  Workspace w;
  double worst = 0.0;
  while (s.time < 1.0) {
    step(m, s, w);
    worst = std::max(worst, std::abs(s.energy.residual));
  }
  const auto& e = s.energy;
  INFO("driven work " << e.driven_work << " J; kinetic " << e.kinetic << ", gravity " << e.gravity_potential
                      << ", buoyancy " << e.buoyancy_potential << ", beam elastic " << e.beam_elastic
                      << ", cohesive " << e.cohesive_elastic << ", damping " << e.beam_damping << ", fracture "
                      << e.fracture << ", drag " << e.drag << "; residual " << e.residual << " J; broken beams "
                      << s.broken_beams);
  CHECK(s.broken_beams > 0);
  CHECK(e.fracture > 0.0);
  CHECK(std::abs(e.residual) < 0.01 * e.driven_work);
  CHECK(worst < 0.01 * e.driven_work);  // at every step, against the total input work
}
