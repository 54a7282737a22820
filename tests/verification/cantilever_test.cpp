// Timoshenko cantilever: a chain of rigid elements joined by beams, the root
// element fixed, a tip load ramped on smoothly. The static tip deflection
// must match P L^3/(3EI) + P L/(kappa G A) (docs/theory.md, "Reference values for verification"): the
// beam between two element centroids is the exact two-node Timoshenko
// element, so only the dynamics and the co-rotational nonlinearity differ.
#include <catch2/catch.hpp>
#include <cmath>

#include "verification/cantilever_scenario.hpp"

using namespace ice;
using ice::test::cantilever;

TEST_CASE("Timoshenko cantilever, slender: tip deflection within 0.5 %", "[verification][beam]") {
  const auto r = cantilever(21, 0.05, 0.1, 0.045);  // L = 1 m, L/h = 22
  INFO("simulated " << r.simulated << " m, analytic " << r.analytic << " m");
  CHECK(std::abs(r.simulated / r.analytic - 1.0) < 0.005);
}

TEST_CASE("Timoshenko cantilever, stubby: tip deflection within 0.5 %, shear term matters", "[verification][beam]") {
  const auto r = cantilever(5, 0.03, 0.1, 0.045);  // L = 0.12 m, L/h = 2.7
  INFO("simulated " << r.simulated << " m, analytic " << r.analytic << " m, bending only " << r.bending_only);
  CHECK(std::abs(r.simulated / r.analytic - 1.0) < 0.005);
  CHECK(std::abs(r.bending_only / r.analytic - 1.0) > 0.05);  // the shear term is not negligible here
}
