// A floating strip of elements (1h x 1h x h prisms in a chain, h = 0.045 m)
// with an edge line load V, against Hetenyi's semi-infinite beam on an
// elastic foundation (docs/theory.md, "Reference values for verification"):
//   w(x) = (2 V beta / (rho_w g)) e^(-beta x) cos(beta x),
//   beta = (3 rho_w g / (E h^3))^(1/4) = 1.4656 1/m (beam, E), edge w/V = 2.988e-4 m per N/m,
//   beta = (rho_w g / (4 D))^(1/4) = 1.4315 1/m for a plate strip in plane strain (D).
// The line load acts on the strip's edge: on the rigid edge element that is
// a force at its centroid plus the moment of the offset h/2. The analytic
// solution is linear (Winkler foundation), so the edge must stay between
// bottom and top of the water line: the profile tests use V = 5 N/m (w =
// 1.5 mm, freeboard 3.15 mm). The breaking load (61.4 N/m) bends the edge
// 18 mm down, deeper than the real ice's freeboard, so that test uses a
// strip of density 500 kg/m^3 (freeboard 22.5 mm): beta, the crack position
// pi/(4 beta) = 0.536 m and the breaking load do not depend on the ice
// density (the foundation modulus is rho_w g). A square strip at that
// density is unstable in roll (it would float on a diagonal), so that strip
// is 3h wide (line loads and stresses are per unit width: beta, the crack
// position and the breaking line load do not depend on the width).
#include <catch2/catch.hpp>
#include <cmath>

#include "verification/floating_strip_scenario.hpp"

using namespace ice;
using namespace ice::test;
using namespace ice::test::strip;

TEST_CASE("Floating strip, edge line load: deflection and profile against Hetenyi", "[verification][floating_beam]") {
  const double V = 5.0;  // N/m: edge deflection 1.5 mm, within the freeboard
  SECTION("uncalibrated lattice against the beam solution (E)") {
    Strip st = floating_strip(false, false);
    const double beta = beta_beam(st.m.beam_material.youngs_modulus);
    CHECK(beta == Approx(1.4656).epsilon(1e-4));
    const Profile p = loaded_profile(st, V, beta);
    INFO("edge: simulated " << p.edge_sim << " m, Hetenyi " << p.edge_ref << " m; max profile error " << p.max_error);
    CHECK(std::abs(p.edge_sim / p.edge_ref - 1.0) < 0.05);
    CHECK(p.max_error < 0.05);
    // Against the plate (plane strain, D) solution the uncalibrated strip
    // is too stiff by the factor 1 - nu^2 in bending: reported, not asserted.
    const double nu = st.m.beam_material.poisson_ratio;
    const double beta_plate = beta_beam(st.m.beam_material.youngs_modulus / (1.0 - nu * nu));
    WARN("uncalibrated edge deflection error against the plate-strip solution (beta = "
         << beta_plate << "): " << 100.0 * (p.edge_sim / (2.0 * V * beta_plate / (rho_w * g)) - 1.0) << " %");
  }
  SECTION("calibrated lattice against the plate-strip solution (D)") {
    Strip st = floating_strip(true, false);
    const double nu = st.m.beam_material.poisson_ratio;
    CHECK(st.m.beam_modulus_scale == Approx(1.0 / (1.0 - nu * nu)).epsilon(0.02));
    const double beta = std::pow(rho_w * g * 12.0 * (1.0 - nu * nu) / (4.0 * st.m.beam_material.youngs_modulus * h * h * h), 0.25);
    CHECK(beta == Approx(1.4315).epsilon(1e-4));
    const Profile p = loaded_profile(st, V, beta);
    INFO("edge: simulated " << p.edge_sim << " m, Hetenyi (D) " << p.edge_ref << " m; max profile error " << p.max_error);
    CHECK(std::abs(p.edge_sim / p.edge_ref - 1.0) < 0.05);
    CHECK(p.max_error < 0.05);
  }
}

TEST_CASE("Floating strip breaks at 61.4 N/m, first crack 0.536 m from the edge", "[verification][floating_beam]") {
  Strip st = floating_strip(false, true, 500.0, 3.0 * h);
  const double T = 8.0;  // slow ramp to 100 N/m
  const double V_max = 100.0;
  double V = 0.0;
  int cracked = -1;
  while (st.s.time < T && cracked < 0) {
    V = V_max * st.s.time / T * test::smooth_ramp(st.s.time, 1.0);
    load_edge(st, V, 3.0 * h);
    step(st.m, st.s, st.w);
    for (int k = 0; k < st.m.beam_count(); ++k)
      if (st.s.bond[k] != BondState::intact) {
        cracked = k;
        break;
      }
  }
  REQUIRE(cracked >= 0);
  const auto& b = st.m.beams[cracked];
  const double x_crack = 0.5 * (st.m.initial_position[b.a].x() + st.m.initial_position[b.b].x());
  INFO("first failure at V = " << V << " N/m, beam " << cracked << " at x = " << x_crack << " m from the edge");
  CHECK(std::abs(x_crack - 0.536) <= h);
  CHECK(std::abs(V / 61.4 - 1.0) < 0.15);
}
