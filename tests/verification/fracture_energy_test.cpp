// Fracture energy: a bar of two beams (fixed end, free middle element,
// driven end pulled slowly along the bar) breaks; the cohesive softening
// must dissipate G_f x face area (docs/theory.md, "Failure and cohesive softening") within 2 %, the
// broken link must be removed and the ledger must close. Both beams reach
// the strength in the same step (same force in series); the softening then
// localises in one, which opens fully, while the other unloads (keeping
// the damage it had reached).
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/lattice.hpp"

using namespace ice;

TEST_CASE("A bar pulled apart dissipates G_f b h", "[verification][fracture]") {
  const double h = 0.045, b = 0.045;
  Model m = test::bare_model(false, false, true);
  const auto ids = test::add_chain(m, 3, h, b, h, 930.0, 0.0, 0.0, BodyKind::fixed);
  m.kind[ids[2]] = BodyKind::driven;  // pulled end: mass kept, inverse mass 0
  m.inv_mass[ids[2]] = 0.0;
  m.inv_inertia[ids[2]] = Mat3::Zero();
  m.drive_velocity = Vec3(1e-4, 0.0, 0.0);  // 0.1 mm/s
  finalize(m);
  m.dt = recommended_time_step(m);
  State s = initial_state(m);
  Workspace w;
  const double delta_f = 2.0 * m.beam_material.fracture_energy / m.beam_material.tensile_strength;  // 0.9 mm
  const double expected = m.beam_material.fracture_energy * b * h;                                   // 0.0365 J
  while (s.pushed_length < 2.0 * delta_f) step(m, s, w);
  int broken = 0;
  for (int k = 0; k < m.beam_count(); ++k) broken += s.bond[k] == BondState::broken;
  INFO("fracture " << s.energy.fracture << " J, expected " << expected << " J; damping " << s.energy.beam_damping
                   << " J; driven work " << s.energy.driven_work << " J; residual " << s.energy.residual << " J");
  CHECK(broken == 1);
  CHECK(std::abs(s.energy.fracture / expected - 1.0) < 0.02);
  CHECK(std::abs(s.energy.residual) < 0.01 * s.energy.driven_work);
}
