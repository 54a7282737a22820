// Crack closure (docs/theory.md, "Failure and cohesive softening"): two
// 45 mm cubes joined by one beam, contact on. The link is pulled open to
// damage D = 0.5, then pushed closed and into compression. A closed crack
// carries compression through the link at the undamaged axial stiffness
// EA/L, its damage and the booked fracture energy do not grow while it is
// shortened, and contact between the two elements stays off (the
// compression is carried once). Pulled open again, it softens from where it
// was and breaks after dissipating G_f b h in all.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/contact_support.hpp"
#include "verification/lattice.hpp"

using namespace ice;

namespace {

// Axial force the link carries, tension positive [N] (the force on the
// driven end, along the bar).
double link_tension(const Workspace& w) { return -w.beam_slot[0][0].x(); }

}  // namespace

TEST_CASE("A cracked link pushed closed carries compression at the intact stiffness", "[verification][fracture]") {
  const double h = 0.045;
  Model m = test::bare_model(false, false, true);
  m.switches.contact = true;
  const auto ids = test::add_chain(m, 2, h, h, h, 930.0, 0.0, 0.0, BodyKind::fixed);
  m.kind[ids[1]] = BodyKind::driven;
  m.inv_mass[ids[1]] = 0.0;
  m.inv_inertia[ids[1]] = Mat3::Zero();
  finalize(m);
  // Both ends are prescribed (fixed, driven): the link's law is followed
  // exactly, with no dynamics to resolve. 0.1 um per step.
  m.dt = 1e-4;
  State s = initial_state(m);
  Workspace w;
  const double EA_L = m.beam_coef[0].axial;  // N/m
  const double speed = 1e-3;                 // m/s

  // Pull open until D = 0.5.
  m.drive_velocity = Vec3(speed, 0.0, 0.0);
  double peak = 0.0;
  while (s.damage[0] < 0.5) {
    step(m, s, w);
    peak = std::max(peak, link_tension(w));
    REQUIRE(s.time < 1.0);
  }
  REQUIRE(s.bond[0] == BondState::cohesive);
  const double sigma_t = m.beam_material.tensile_strength, A = h * h;
  INFO("peak tension " << peak << " N, sigma_t A " << sigma_t * A << " N");
  CHECK(peak == Approx(sigma_t * A).epsilon(0.02));
  // Push closed and 0.8 mm into compression. (A step's forces come from
  // the positions before its update: the first push step still opens the
  // link by one increment, so damage and fracture energy are taken when
  // it has closed.)
  m.drive_velocity = Vec3(-speed, 0.0, 0.0);
  const double x_rest = m.initial_position[ids[1]].x();
  double worst_stiffness_error = 0.0, largest_contact = 0.0, compression = 0.0;
  double D_open = -1.0, fracture_open = 0.0;
  while (s.position[ids[1]].x() > x_rest - 0.8e-3) {
    const double u_before = s.position[ids[1]].x() - x_rest;  // extension of the link at this step's forces
    if (u_before < 0.0 && D_open < 0.0) D_open = s.damage[0], fracture_open = s.energy.fracture;
    step(m, s, w);
    const double u = u_before;
    largest_contact = std::max(largest_contact, contact_test::contact_force_on(w, ids[1]).norm());
    if (u < -0.05e-3) {
      compression = -link_tension(w);
      worst_stiffness_error = std::max(worst_stiffness_error, std::abs(link_tension(w) / (EA_L * u) - 1.0));
    }
  }
  INFO("compression " << compression << " N at 0.8 mm (intact EA/L u: " << EA_L * 0.8e-3 << " N); damage "
                      << D_open << " -> " << s.damage[0] << "; fracture energy " << fracture_open << " -> "
                      << s.energy.fracture << " J");
  CHECK(s.bond[0] == BondState::cohesive);
  CHECK(worst_stiffness_error < 0.01);
  CHECK(compression == Approx(EA_L * 0.8e-3).epsilon(0.01));
  CHECK(s.damage[0] == D_open);
  CHECK(s.energy.fracture <= fracture_open * (1.0 + 1e-9));
  CHECK(largest_contact == 0.0);

  // Pulled open again: softens on from D = 0.5 and breaks; the whole work
  // of fracture is still G_f b h, and the ledger closes.
  m.drive_velocity = Vec3(speed, 0.0, 0.0);
  const double delta_f = 2.0 * m.beam_material.fracture_energy / sigma_t;
  while (s.bond[0] != BondState::broken) {
    step(m, s, w);
    REQUIRE(s.position[ids[1]].x() < x_rest + 2.0 * delta_f);
  }
  const double expected = m.beam_material.fracture_energy * A;
  INFO("fracture " << s.energy.fracture << " J, G_f b h " << expected << " J; residual " << s.energy.residual
                   << " J, driven work " << s.energy.driven_work << " J");
  CHECK(s.energy.fracture == Approx(expected).epsilon(0.02));
  CHECK(std::abs(s.energy.residual) < 0.01 * expected);
}
