// The pair force law on its own (docs/theory.md, "Contact"): elastic, viscous,
// plastic normal force, irreversible crushing, tangential spring with
// Coulomb cap, and the energy each part stores or dissipates.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/contact.hpp"

using namespace ice;

namespace {

ContactCoefficients coeff() {
  ContactCoefficients c;
  c.normal_stiffness = 70e6 / 0.045;
  c.contact_length = 0.045;
  c.damping_ratio = 0.0;
  c.plastic_limit = 40e3;
  c.tangential_stiffness = 2e6;
  c.friction_ice_ice = 0.34;
  c.friction_ice_structure = 0.07;
  return c;
}

Overlap flat(double depth, double area, const Vec3& n = Vec3::UnitZ()) {
  Overlap o;
  o.volume = depth * area;
  o.area = area;
  o.area_vector_a = area * n;
  o.centroid = Vec3::Zero();
  return o;
}

}  // namespace

TEST_CASE("elastic normal force is k_n V along the area vector") {
  const auto c = coeff();
  ContactPair h;
  const double A = 0.01, d = 1e-7;  // k_n V = 1.56 N, well below sigma_p A = 400 N
  const Vec3 n = Vec3(1, 2, 2).normalized();
  const PairForce f = pair_force(c, flat(d, A, n), Vec3::Zero(), 1.0, 0.34, 1e-4, h);
  REQUIRE(f.in_contact);
  CHECK(f.normal == Approx(c.normal_stiffness * d * A).epsilon(1e-12));
  CHECK((f.force_b - f.normal * n).norm() < 1e-12 * f.normal);
  CHECK(h.plastic_volume == 0.0);
  CHECK(f.stored == Approx(0.5 * c.normal_stiffness * A * d * d).epsilon(1e-12));
}

TEST_CASE("crushing caps the normal force at sigma_p A and reports the excess volume") {
  const auto c = coeff();
  ContactPair h;
  const double A = 0.01, dt = 1e-4;
  const double d_yield = c.plastic_limit / c.normal_stiffness;  // 25.7 um
  PairForce f = pair_force(c, flat(0.5 * d_yield, A), Vec3::Zero(), 1.0, 0.0, dt, h);
  CHECK_FALSE(f.yielded);
  CHECK(f.excess_volume == 0.0);
  CHECK(f.normal == Approx(0.5 * c.plastic_limit * A).epsilon(1e-12));
  f = pair_force(c, flat(3.0 * d_yield, A), Vec3::Zero(), 1.0, 0.0, dt, h);
  CHECK(f.yielded);
  CHECK(f.normal == Approx(c.plastic_limit * A).epsilon(1e-12));
  CHECK(f.excess_volume == Approx(2.0 * d_yield * A).epsilon(1e-12));
  CHECK(f.plastic == Approx(c.plastic_limit * f.excess_volume).epsilon(1e-12));
  CHECK(h.plastic_volume == Approx(2.0 * d_yield * A).epsilon(1e-12));
  // The stored elastic energy is that of the capped overlap: k_n V_e^2 / (2A).
  CHECK(h.elastic_energy == Approx(0.5 * c.plastic_limit * A * d_yield).epsilon(1e-9));
  // No elastic overlap: no force, the spring and overlap energies released.
  f = pair_force(c, Overlap{}, Vec3::Zero(), 1.0, 0.0, dt, h);
  CHECK_FALSE(f.in_contact);
  CHECK(f.normal == 0.0);
  CHECK(f.elastic_energy_change == Approx(-0.5 * c.plastic_limit * A * d_yield).epsilon(1e-9));
  CHECK(h.elastic_energy == 0.0);
}

TEST_CASE("viscous part gives the pair's damping ratio and is never tensile") {
  auto c = coeff();
  c.damping_ratio = 0.75;
  c.plastic_limit = 1e12;
  const double A = 0.01, d = 1e-6, mass = 2.0, v = 0.3;
  ContactPair h;
  // Approaching (B moves towards A: relative velocity along -n).
  PairForce f = pair_force(c, flat(d, A), Vec3(0, 0, -v), mass, 0.0, 1e-4, h);
  const double ccrit = 2.0 * std::sqrt(c.normal_stiffness * A * mass);
  CHECK(f.normal - f.elastic == Approx(0.75 * ccrit * v).epsilon(1e-12));
  CHECK(f.damping == Approx(0.75 * ccrit * v * v * 1e-4).epsilon(1e-12));
  // Fast separation: the viscous pull would exceed the elastic push.
  ContactPair h2;
  f = pair_force(c, flat(d, A), Vec3(0, 0, 100.0), mass, 0.0, 1e-4, h2);
  CHECK(f.normal == 0.0);
  CHECK(f.damping >= 0.0);
  CHECK(f.damping == Approx(f.elastic * 100.0 * 1e-4).epsilon(1e-12));
  // A fixed c_n overrides the ratio.
  c.normal_damping = 5e5;
  ContactPair h3;
  f = pair_force(c, flat(d, A), Vec3(0, 0, -v), mass, 0.0, 1e-4, h3);
  CHECK(f.normal - f.elastic == Approx(5e5 * A * v).epsilon(1e-12));
}

TEST_CASE("tangential spring sticks, then slides at mu f_n, dissipating mu f_n x slip") {
  auto c = coeff();
  c.plastic_limit = 1e12;
  const double A = 0.01, d = 1e-6, dt = 1e-4, mu = 0.34;
  ContactPair h;
  const double fn = c.normal_stiffness * d * A;
  const double v = 1e-3;  // tangential sliding speed of B relative to A along +x
  // Stick: the spring grows by k_t v dt per step, against the motion; the
  // only loss is the integration's k_t (v dt)^2 / 2 per step.
  PairForce f = pair_force(c, flat(d, A), Vec3(v, 0, 0), 1.0, mu, dt, h);
  CHECK(f.force_b.x() == Approx(-c.tangential_stiffness * v * dt).epsilon(1e-12));
  CHECK(f.friction == Approx(0.5 * c.tangential_stiffness * v * v * dt * dt).epsilon(1e-9));
  int steps = 1;
  while (-f.force_b.x() < mu * fn * (1 - 1e-12)) {
    f = pair_force(c, flat(d, A), Vec3(v, 0, 0), 1.0, mu, dt, h);
    CHECK(f.friction >= 0.0);
    ++steps;
    REQUIRE(steps < 100000);
  }
  CHECK(steps == static_cast<int>(std::ceil(mu * fn / (c.tangential_stiffness * v * dt))));
  CHECK(-f.force_b.x() == Approx(mu * fn).epsilon(1e-12));
  // Sliding on: each step dissipates mu f_n v dt exactly.
  for (int i = 0; i < 10; ++i) {
    f = pair_force(c, flat(d, A), Vec3(v, 0, 0), 1.0, mu, dt, h);
    CHECK(f.friction == Approx(mu * fn * v * dt).epsilon(1e-9));
  }
  // Rotating the contact plane keeps the spring's length, in the new plane.
  const Vec3 n2 = Vec3(0.3, 0, 1).normalized();
  const double len = h.tangential_spring.norm();
  f = pair_force(c, flat(d, A, n2), Vec3::Zero(), 1.0, mu, dt, h);
  CHECK(std::abs(h.tangential_spring.dot(n2)) < 1e-12 * len);
  CHECK(h.tangential_spring.norm() == Approx(std::min(len, mu * f.normal)).epsilon(1e-12));
}

TEST_CASE("contact coefficients follow the documented rules and overrides") {
  Model m;
  m.ice_thickness = 0.045;
  m.beam_material.youngs_modulus = 70e6;
  m.beam_material.poisson_ratio = 0.3;
  ContactCoefficients c = contact_coefficients(m);
  CHECK(c.normal_stiffness == Approx(70e6 / 0.045).epsilon(1e-15));
  CHECK(c.tangential_stiffness == Approx(70e6 * 0.045 * 2 * 0.7 / 1.7).epsilon(1e-15));
  CHECK(c.damping_ratio == 0.75);
  CHECK(c.plastic_limit == 40e3);
  m.contact.contact_length = 0.09;
  m.contact.tangential_stiffness = 123.0;
  c = contact_coefficients(m);
  CHECK(c.normal_stiffness == Approx(70e6 / 0.09).epsilon(1e-15));
  CHECK(c.tangential_stiffness == 123.0);
  m.contact.normal_stiffness = 5e8;
  CHECK(contact_coefficients(m).normal_stiffness == 5e8);
  m.contact.plastic_limit = -1.0;
  CHECK_THROWS_AS(contact_coefficients(m), Error);
}
