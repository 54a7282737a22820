// Floating equilibrium and heave of a free slab (docs/theory.md, "Reference values for verification"):
// draft rho_i/rho_w h = 0.04185 m and omega = sqrt(rho_w g/(rho_i h)) =
// 15.31 rad/s for h = 0.045 m (no added mass: still water, no waves).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "verification/heave_scenario.hpp"

using namespace ice;
using namespace ice::test;
using namespace ice::test::slab;

TEST_CASE("Floating slab settles to the draft rho_i/rho_w h within 1e-4", "[verification][water]") {
  Slab sl = released_slab(0.0005, 1.0);
  const double expected = 0.04185;
  // At this small amplitude the one-sided drag (only the bottom face moving
  // down meets drag) shifts the mean by about 3 A^2 = 1e-7 m. Run 8 s; then average the draft over whole oscillation periods (from
  // the first to the last maximum of the draft in the last 3 s).
  std::vector<double> t, d;
  while (sl.s.time < 8.0) {
    step(sl.m, sl.s, sl.w);
    if (sl.s.time > 5.0) t.push_back(sl.s.time), d.push_back(draft_of(sl));
  }
  std::vector<int> peaks;
  for (std::size_t k = 1; k + 1 < d.size(); ++k)
    if (d[k] > d[k - 1] && d[k] >= d[k + 1]) peaks.push_back(static_cast<int>(k));
  REQUIRE(peaks.size() >= 3);
  double integral = 0.0;
  for (int k = peaks.front(); k < peaks.back(); ++k) integral += 0.5 * (d[k] + d[k + 1]) * (t[k + 1] - t[k]);
  const double mean = integral / (t[peaks.back()] - t[peaks.front()]);
  const double amplitude = d[peaks.back()] - mean;
  INFO("mean draft " << mean << " m, remaining amplitude " << amplitude << " m");
  CHECK(std::abs(mean / expected - 1.0) < 1e-4);
  CHECK(amplitude < 0.0005);  // drag took energy out
}

TEST_CASE("Floating slab heaves at omega = sqrt(rho_w g/(rho_i h)) within 2 %", "[verification][water]") {
  Slab sl = released_slab(0.001, 0.0);
  const double draft = 0.04185;
  const Heave r = heave(sl, draft, 3.0);  // upward crossings of the draft through the equilibrium
  const std::vector<double>& crossings = r.crossings;
  REQUIRE(crossings.size() >= 4);
  const double omega = r.omega;
  INFO("omega " << omega << " rad/s from " << crossings.size() << " crossings");
  CHECK(std::abs(omega / 15.31 - 1.0) < 0.02);
  // No drag, no damping: the ledger closes (buoyancy and gravity potentials).
  INFO("residual " << sl.s.energy.residual << " J, kinetic " << sl.s.energy.kinetic << " gravity " << sl.s.energy.gravity_potential << " buoyancy " << sl.s.energy.buoyancy_potential);
  CHECK(std::abs(sl.s.energy.residual) < 1e-3 * 0.5 * 1000.0 * 9.81 * 0.25 * 0.001 * 0.001);
}
