// Head-on impact of two hexagonal ice prisms, face to face, no gravity, no
// water (docs/theory.md, "Contact"). Frictionless and undamped with the plastic
// limit out of reach, the contact is a linear spring k_n A: the kinetic
// energy after separation equals the energy before (0.5 %), momentum is
// conserved exactly. With contact damping the restitution coefficient falls
// below 1 and decreases as the damping ratio grows.
#include <catch2/catch.hpp>

#include <vector>

#include "contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

namespace {

struct Impact {
  double energy_before = 0, energy_after = 0, restitution = 0;
  Vec3 momentum_before = Vec3::Zero(), momentum_after = Vec3::Zero();
  int contact_steps = 0;
};

Impact impact(double damping_ratio) {
  const double R = 0.1, h = 0.045, v0 = 0.5;
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(R * std::cos(pi / 6 + k * pi / 3), R * std::sin(pi / 6 + k * pi / 3));
  const double apothem = R * std::cos(pi / 6);
  Model m = bare_model();
  m.contact.damping_ratio = damping_ratio;
  m.contact.friction_ice_ice = 0.0;
  m.contact.plastic_limit = 1e15;  // elastic: no crushing
  ConvexPolyhedron p = ConvexPolyhedron::prism(hex, 0.0, h);
  const int a = add_body(m, p, m.ice_density, BodyKind::dynamic, BodyRole::ice);
  const int b = add_body(m, p.transformed(Mat3::Identity(), Vec3(2 * apothem + 1e-4, 0, 0)), m.ice_density,
                         BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  m.dt = 0.25 * contact_time_step_limit(m);
  State s = initial_state(m);
  s.velocity[a] = Vec3(v0, 0, 0);
  Workspace w;
  Impact r;
  r.energy_before = kinetic_energy(m, s, a) + kinetic_energy(m, s, b);
  r.momentum_before = m.mass[a] * s.velocity[a] + m.mass[b] * s.velocity[b];
  bool touched = false;
  for (int i = 0; i < 200000; ++i) {
    step(m, s, w);
    if (!s.contacts.empty()) touched = true, ++r.contact_steps;
    if (touched && s.contacts.empty()) break;
  }
  REQUIRE(touched);
  REQUIRE(s.contacts.empty());
  r.energy_after = kinetic_energy(m, s, a) + kinetic_energy(m, s, b);
  r.momentum_after = m.mass[a] * s.velocity[a] + m.mass[b] * s.velocity[b];
  r.restitution = (s.velocity[b].x() - s.velocity[a].x()) / v0;
  return r;
}

}  // namespace

TEST_CASE("contact: undamped frictionless impact of two prisms conserves energy") {
  const Impact r = impact(0.0);
  INFO("contact steps " << r.contact_steps);
  CHECK(r.contact_steps > 10);
  CHECK(std::abs(r.energy_after - r.energy_before) < 0.005 * r.energy_before);
  CHECK((r.momentum_after - r.momentum_before).norm() < 1e-12 * r.momentum_before.norm());
  CHECK(r.restitution == Approx(1.0).epsilon(0.005));
}

TEST_CASE("contact: restitution falls with the contact damping ratio") {
  double previous = impact(0.0).restitution;
  for (double zeta : {0.25, 0.5, 0.75}) {
    const Impact r = impact(zeta);
    INFO("zeta " << zeta << " restitution " << r.restitution);
    CHECK(r.restitution < previous - 0.05);
    CHECK(r.restitution > 0.0);
    CHECK(r.energy_after < r.energy_before);
    CHECK((r.momentum_after - r.momentum_before).norm() < 1e-12 * r.momentum_before.norm());
    previous = r.restitution;
  }
  CHECK(previous < 0.5);  // zeta = 0.75 (the paper's value) is strongly dissipative
}
