// Model assembly: exact mass properties, re-centring, beam frames, CSR
// adjacency, derived beam coefficients and the calibration factor.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/model.hpp"
#include "ice/state.hpp"

using namespace ice;

TEST_CASE("add_body: exact mass properties of a box, stored re-centred", "[model]") {
  Model m;
  const Vec3 lo(1.0, 2.0, -0.04), hi(1.3, 2.5, 0.005);  // 0.3 x 0.5 x 0.045
  const int id = add_body(m, ConvexPolyhedron::box(lo, hi), 930.0, BodyKind::dynamic, BodyRole::ice);
  const double a = 0.3, b = 0.5, c = 0.045, mass = 930.0 * a * b * c;
  CHECK(m.mass[id] == Approx(mass).epsilon(1e-12));
  CHECK(m.inv_mass[id] == Approx(1.0 / mass).epsilon(1e-12));
  CHECK((m.initial_position[id] - 0.5 * (lo + hi)).norm() < 1e-12);
  CHECK(m.inertia[id](0, 0) == Approx(mass * (b * b + c * c) / 12.0).epsilon(1e-10));
  CHECK(m.inertia[id](1, 1) == Approx(mass * (a * a + c * c) / 12.0).epsilon(1e-10));
  CHECK(m.inertia[id](2, 2) == Approx(mass * (a * a + b * b) / 12.0).epsilon(1e-10));
  CHECK(std::abs(m.inertia[id](0, 1)) < 1e-12 * mass);
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : m.shape[id].vertices) mean += v;
  CHECK((mean / m.shape[id].vertices.size()).norm() < 1e-12);  // centroid at the origin
  CHECK(m.radius[id] == Approx(0.5 * std::sqrt(a * a + b * b + c * c)).epsilon(1e-12));
  // Driven: mass kept, not integrated; fixed: no mass.
  const int d = add_body(m, ConvexPolyhedron::box(lo, hi), 930.0, BodyKind::driven, BodyRole::ice);
  const int f = add_body(m, ConvexPolyhedron::box(lo, hi), 930.0, BodyKind::fixed, BodyRole::structure);
  CHECK(m.mass[d] == Approx(mass));
  CHECK(m.inv_mass[d] == 0.0);
  CHECK(m.mass[f] == 0.0);
  CHECK(m.inv_inertia[f].norm() == 0.0);
  CHECK_THROWS_AS(add_body(m, ConvexPolyhedron::box(lo, hi), -1.0, BodyKind::dynamic, BodyRole::ice), Error);
}

TEST_CASE("add_beam: right-handed frame, also for a vertical chord; CSR adjacency", "[model]") {
  Model m;
  const int a = add_body(m, ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1)), 900, BodyKind::dynamic, BodyRole::ice);
  const int b = add_body(m, ConvexPolyhedron::box(Vec3(0, 0, 1), Vec3(1, 1, 2)), 900, BodyKind::dynamic, BodyRole::ice);
  const int c = add_body(m, ConvexPolyhedron::box(Vec3(1, 0, 0), Vec3(2, 1, 1)), 900, BodyKind::dynamic, BodyRole::ice);
  const int vertical = add_beam(m, b, a, rectangular_section(1, 1, 0));  // given in reverse order
  const int horizontal = add_beam(m, a, c, rectangular_section(1, 1, 0));
  CHECK(m.beams[vertical].a == a);
  CHECK(m.beams[vertical].section.length == Approx(1.0));
  for (int k : {vertical, horizontal}) {
    const Mat3& F = m.beams[k].frame;
    CHECK((F.transpose() * F - Mat3::Identity()).norm() < 1e-12);
    CHECK(F.determinant() == Approx(1.0));
  }
  CHECK((m.beams[horizontal].frame.col(2) - Vec3::UnitZ()).norm() < 1e-12);  // e3 vertical for a sheet
  CHECK_THROWS_AS(add_beam(m, a, a, rectangular_section(1, 1, 1)), Error);
  finalize(m);
  REQUIRE(m.body_beam_start.size() == 4);
  CHECK(m.body_beam_start[1] - m.body_beam_start[0] == 2);  // a has both beams
  CHECK(m.body_beams[m.body_beam_start[a]] == vertical);
  CHECK(m.body_beams[m.body_beam_start[a] + 1] == horizontal);
  CHECK(m.body_beams[m.body_beam_start[c]] == horizontal);
}

TEST_CASE("finalize: Timoshenko coefficients, damping ratio and calibration of a chain", "[model]") {
  Model m;
  const double h = 0.045, dx = 0.045;
  std::vector<int> ids;
  for (int i = 0; i < 40; ++i)
    ids.push_back(add_body(m, ConvexPolyhedron::box(Vec3(i * dx, 0, 0), Vec3((i + 1) * dx, h, h)), 930,
                           BodyKind::dynamic, BodyRole::ice));
  for (int i = 0; i + 1 < 40; ++i) add_beam(m, ids[i], ids[i + 1], rectangular_section(h, h, dx));
  finalize(m);
  const BeamCoefficients& c = m.beam_coef[0];
  const BeamSection& s = m.beams[0].section;
  const double E = 70e6, G = E / 2.6;
  const double phi = 12 * E * s.i_out / (s.kappa * G * s.area * dx * dx);
  CHECK(phi == Approx(2.6 / (5.0 / 6.0)).epsilon(1e-12));  // 1h elements: Phi = 3.12
  CHECK(c.axial == Approx(E * s.area / dx));
  CHECK(c.bend_out1 + c.bend_out2 == Approx(6 * E * s.i_out / (dx * (1 + phi))));
  // Axial mode of the pair with the reduced mass has damping ratio 0.75:
  const double m_red = 0.5 * m.mass[0];
  CHECK(c.damping_time * c.axial == Approx(2 * 0.75 * std::sqrt(c.axial * m_red)));
  CHECK(m.beam_modulus_scale == 1.0);
  m.beam_material.calibrate = true;
  finalize(m);
  // Chain: plan area 40 dx h, 39 beams of E h^4/12 dx each: s = D/D_lattice.
  CHECK(m.beam_modulus_scale == Approx(40.0 / 39.0 / (1 - 0.09)).epsilon(1e-12));
  CHECK(m.beams[0].youngs_modulus == Approx(E * m.beam_modulus_scale));
}

TEST_CASE("initial_state: at rest, all beams intact", "[model]") {
  Model m;
  add_body(m, ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1)), 900, BodyKind::dynamic, BodyRole::ice);
  add_body(m, ConvexPolyhedron::box(Vec3(1, 0, 0), Vec3(2, 1, 1)), 900, BodyKind::dynamic, BodyRole::ice);
  add_beam(m, 0, 1, rectangular_section(1, 1, 1));
  finalize(m);
  const State s = initial_state(m);
  CHECK(s.position == m.initial_position);
  CHECK(s.velocity[1].norm() == 0.0);
  CHECK(s.orientation[0].coeffs() == Quat::Identity().coeffs());
  CHECK(s.bond[0] == BondState::intact);
  CHECK(s.damage[0] == 0.0);
}

TEST_CASE("escaped_bodies counts the dynamic bodies whose centroid has left the tank's plan extent", "[model]") {
  // A fixed cover 10 m x 4 m (the tank) and two dynamic blocks on it.
  Model m;
  add_body(m, ConvexPolyhedron::box(Vec3(0, 0, -0.045), Vec3(10, 4, 0)), 930.0, BodyKind::fixed, BodyRole::ice_cover);
  const int a = add_body(m, ConvexPolyhedron::box(Vec3(1, 1, 0), Vec3(1.2, 1.2, 0.045)), 930.0, BodyKind::dynamic,
                         BodyRole::ice);
  const int b = add_body(m, ConvexPolyhedron::box(Vec3(9.7, 3.7, 0), Vec3(9.9, 3.9, 0.045)), 930.0,
                         BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  CHECK(m.tank_min.isApprox(Vec2(0, 0)));
  CHECK(m.tank_max.isApprox(Vec2(10, 4)));
  State s = initial_state(m);
  CHECK(escaped_bodies(m, s) == 0);
  s.position[b] = Vec3(9.99, 3.99, -2.0);  // deep below the cover, still inside in plan
  CHECK(escaped_bodies(m, s) == 0);
  s.position[b] = Vec3(9.99, 4.01, -0.5);  // out past the side, under the cover's edge
  CHECK(escaped_bodies(m, s) == 1);
  s.position[a] = Vec3(-0.3, 2.0, 0.3);  // out past the end, above the cover
  CHECK(escaped_bodies(m, s) == 2);
  s.position[0] = Vec3(20, 20, 0);  // fixed bodies are not counted
  CHECK(escaped_bodies(m, s) == 2);
}
