// Energy ledger with contact (docs/theory.md, "Energy ledger", "Contact"):
// tilted ice blocks dropped onto a fixed plate and onto each other bounce,
// crush, slide and come to rest. Every contact term is active, and the
// ledger closes: |residual| below 1 % of the energy released (potential
// energy lost plus the initial kinetic energy), at every step.
#include <catch2/catch.hpp>

#include "contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

TEST_CASE("contact: energy ledger with contact terms closes to 1 %") {
  Model m = bare_model();
  m.switches.gravity = true;
  add_structure(m, ConvexPolyhedron::box(Vec3(-2, -2, -0.3), Vec3(2, 2, 0)), "floor", StructureType::wall);
  const ConvexPolyhedron box = ConvexPolyhedron::box(Vec3(-0.1, -0.07, -0.0225), Vec3(0.1, 0.07, 0.0225));
  for (int i = 0; i < 6; ++i) {
    const Mat3 R = (Eigen::AngleAxisd(0.3 + 0.2 * i, Vec3::UnitX()) * Eigen::AngleAxisd(0.5 * i, Vec3::UnitZ()) *
                    Eigen::AngleAxisd(0.15 * i, Vec3::UnitY()))
                       .toRotationMatrix();
    // Two columns of three, 0.27 m apart vertically (bounding radius 0.124 m):
    // no overlap at the start, block-on-block impacts on the way down.
    const Vec3 at(0.3 * (i % 2) + 0.03 * i, 0.02 * i, 0.15 + 0.27 * (i / 2));
    add_body(m, box.transformed(R, at), m.ice_density, BodyKind::dynamic, BodyRole::ice);
  }
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  State s = initial_state(m);
  // Some sideways motion so the blocks slide on landing.
  for (int i = 1; i < m.body_count(); ++i) s.velocity[i] = Vec3(0.3 * ((i % 2) ? 1 : -1), 0.1 * i, 0.0);
  // The ledger counts the initial kinetic energy as stored: its residual
  // starts at -KE_0 and must stay there.
  double ke0 = 0.0;
  for (int i = 0; i < m.body_count(); ++i) ke0 += kinetic_energy(m, s, i);
  const double r0 = -ke0;
  Workspace w;
  const int steps = static_cast<int>(1.5 / m.dt);
  double worst = 0.0;
  for (int i = 0; i < steps; ++i) {
    step(m, s, w);
    const double released = std::abs(s.energy.gravity_potential) + ke0;
    worst = std::max(worst, std::abs(s.energy.residual - r0) / released);
  }
  const EnergyLedger& e = s.energy;
  INFO("potential " << e.gravity_potential << " kinetic " << e.kinetic << " elastic " << e.contact_elastic
                    << " damping " << e.contact_damping << " plastic " << e.contact_plastic << " friction "
                    << e.friction << " residual " << e.residual << " worst " << worst);
  const double released = -e.gravity_potential + ke0;
  REQUIRE(released > 0.1);
  CHECK(e.contact_damping > 0.01 * released);
  CHECK(e.contact_plastic > 0.01 * released);
  CHECK(e.friction > 0.01 * released);
  CHECK(std::abs(e.residual - r0) < 0.01 * released);
  CHECK(worst < 0.01);
}
