// Head-on impact of two hexagonal ice prisms, face to face, no gravity, no
// water (docs/theory.md, "Contact"). Frictionless and undamped with the plastic
// limit out of reach, the contact is a linear spring k_n A: the kinetic
// energy after separation equals the energy before (0.5 %), momentum is
// conserved exactly. With contact damping the restitution coefficient falls
// below 1 and decreases as the damping ratio grows.
#include <catch2/catch.hpp>

#include "verification/impact_scenario.hpp"

using namespace ice;
using namespace ice::contact_test;

namespace {

// The impact, stopped if the prisms never touched or never separated.
Impact checked_impact(double damping_ratio) {
  const Impact r = impact(damping_ratio);
  REQUIRE(r.touched);
  REQUIRE(r.separated);
  return r;
}

}  // namespace

TEST_CASE("contact: undamped frictionless impact of two prisms conserves energy") {
  const Impact r = checked_impact(0.0);
  INFO("contact steps " << r.contact_steps);
  CHECK(r.contact_steps > 10);
  CHECK(std::abs(r.energy_after - r.energy_before) < 0.005 * r.energy_before);
  CHECK((r.momentum_after - r.momentum_before).norm() < 1e-12 * r.momentum_before.norm());
  CHECK(r.restitution == Approx(1.0).epsilon(0.005));
}

TEST_CASE("contact: restitution falls with the contact damping ratio") {
  double previous = checked_impact(0.0).restitution;
  for (double zeta : {0.25, 0.5, 0.75}) {
    const Impact r = checked_impact(zeta);
    INFO("zeta " << zeta << " restitution " << r.restitution);
    CHECK(r.restitution < previous - 0.05);
    CHECK(r.restitution > 0.0);
    CHECK(r.energy_after < r.energy_before);
    CHECK((r.momentum_after - r.momentum_before).norm() < 1e-12 * r.momentum_before.norm());
    previous = r.restitution;
  }
  CHECK(previous < 0.5);  // zeta = 0.75 (the paper's value) is strongly dissipative
}
