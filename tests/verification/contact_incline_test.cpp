// A block on an inclined plane (docs/theory.md, "Contact", friction): with
// mu = 0.34 (friction angle 18.78 deg) it stays put at 17.8 deg and slides
// at 19.8 deg with acceleration g (sin theta - mu cos theta) (2 %). On the
// 50 deg structure plane (mu = 0.07) the load on the structure is the exact
// reaction of the contact force on the ice, which the block's momentum
// change confirms (1e-9 relative).
#include <catch2/catch.hpp>

#include "verification/incline_scenario.hpp"

using namespace ice;
using namespace ice::contact_test;

TEST_CASE("contact: block stays on a 17.8 deg slope with mu = 0.34") {
  Slope sl = slope(17.8, BodyRole::ice_cover);
  Model& m = sl.m;
  State s = initial_state(m);
  Workspace w;
  const int steps = static_cast<int>(1.0 / m.dt);
  for (int i = 0; i < steps; ++i) step(m, s, w);
  const double moved = (s.position[sl.block] - m.initial_position[sl.block]).dot(sl.downhill);
  INFO("moved " << moved << " m, speed " << s.velocity[sl.block].norm());
  CHECK(std::abs(moved) < 1e-4);  // the tangential spring's stretch only (~2 um)
  CHECK(s.velocity[sl.block].norm() < 1e-4);
}

TEST_CASE("contact: block slides on a 19.8 deg slope at g (sin - mu cos)") {
  Slope sl = slope(19.8, BodyRole::ice_cover);
  const Sliding r = sliding(sl, 19.8);
  INFO("acceleration " << r.acceleration << " expected " << r.expected);
  CHECK(r.acceleration == Approx(r.expected).epsilon(0.02));
}

TEST_CASE("contact: structure load is the reaction of the ice (block on the 50 deg plane)") {
  Slope sl = slope(50.0, BodyRole::structure);
  Model& m = sl.m;
  State s = initial_state(m);
  Workspace w;
  const int b = sl.block;
  const Vec3 weight(0, 0, -m.mass[b] * m.gravity);
  double worst_reaction = 0.0, worst_momentum = 0.0;
  int loaded = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 v_before = s.velocity[b];
    step(m, s, w);
    const Vec3 on_ice = contact_force_on(w, b);
    const Vec3 load = s.structure_force[0];
    if (load.norm() == 0.0) continue;
    ++loaded;
    worst_reaction = std::max(worst_reaction, (load + on_ice).norm() / load.norm());
    // The integrator: m (v_new - v_old) / dt = contact + weight.
    const Vec3 from_momentum = m.mass[b] * (s.velocity[b] - v_before) / m.dt - weight;
    worst_momentum = std::max(worst_momentum, (load + from_momentum).norm() / load.norm());
    // Moment about the origin: the structure's equals minus the contact's on ice.
    const ContactWorkspace& cw = w.contact;
    Vec3 moment_on_ice = Vec3::Zero();
    for (std::size_t k = 0; k < cw.candidates.size(); ++k)
      if (cw.slot[k].active) moment_on_ice += cw.slot[k].point.cross(cw.candidates[k].b == b ? cw.slot[k].force_b : Vec3(-cw.slot[k].force_b));
    CHECK((s.structure_moment[0] + moment_on_ice).norm() <= 1e-9 * s.structure_moment[0].norm());
  }
  INFO("worst relative reaction error " << worst_reaction << ", momentum " << worst_momentum);
  CHECK(loaded > 2000);
  CHECK(worst_reaction < 1e-9);
  CHECK(worst_momentum < 1e-9);
  // The block slides down the 50 deg plane (mu = 0.07 < tan 50 deg).
  CHECK(s.velocity[b].dot(sl.downhill) > 0.5 * 3000 * m.dt * m.gravity * (std::sin(50 * pi / 180) - 0.07 * std::cos(50 * pi / 180)));
}
