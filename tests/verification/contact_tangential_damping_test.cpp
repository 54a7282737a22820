// Tangential contact damping (docs/theory.md, "Contact"): a block resting
// on a fixed floor is given a small sideways speed that its friction holds
// (stick). Its tangential spring then rings; the dashpot in parallel, at
// the derived c_t = 2 zeta sqrt(k_t m_r) with zeta = 0.75, brings it to rest
// within a few periods and books the kinetic energy it had as contact
// damping (no slip: the friction term stays ~0). Without the dashpot the
// ringing persists.
#include <catch2/catch.hpp>
#include <cmath>

#include "verification/contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

namespace {

struct Ringing {
  double speed_after = 0.0;   // block speed 50 ms after the kick [m/s]
  double kinetic = 0.0;       // kinetic energy given by the kick [J]
  double damping = 0.0;       // contact damping booked after the kick [J]
  double friction = 0.0;      // friction booked after the kick [J]
};

Ringing ring(double tangential_damping) {
  Model m = bare_model();
  m.switches.gravity = true;
  m.contact.tangential_damping = tangential_damping;  // 0: derived
  const double b = 0.2, h = 0.045;
  add_body(m, ConvexPolyhedron::box(Vec3(-0.5, -0.5, -0.1), Vec3(0.5, 0.5, 0.0)), 1.0, BodyKind::fixed,
           BodyRole::ice_cover);
  const int block = add_body(m, ConvexPolyhedron::box(Vec3(-b / 2, -b / 2, 0.0), Vec3(b / 2, b / 2, h)),
                             m.ice_density, BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  State s = initial_state(m);
  Workspace w;
  // Settle on the floor.
  for (int k = 0; k < static_cast<int>(0.5 / m.dt); ++k) step(m, s, w);
  REQUIRE(s.velocity[block].norm() < 1e-7);
  // Kick: 1 mm/s sideways. The spring force it takes to stop it,
  // v sqrt(k_t m) ~ 0.05 N, is far below the friction limit mu m g ~ 6 N.
  const double v0 = 1e-3;
  s.velocity[block].x() += v0;
  Ringing r;
  r.kinetic = 0.5 * m.mass[block] * v0 * v0;
  const double damping0 = s.energy.contact_damping, friction0 = s.energy.friction;
  for (int k = 0; k < static_cast<int>(0.05 / m.dt); ++k) step(m, s, w);
  r.speed_after = s.velocity[block].norm();
  r.damping = s.energy.contact_damping - damping0;
  r.friction = s.energy.friction - friction0;
  return r;
}

}  // namespace

TEST_CASE("A tangential contact dashpot brings a sticking block's ringing to rest", "[verification][contact]") {
  const Ringing damped = ring(0.0);
  INFO("derived c_t: speed after 50 ms " << damped.speed_after << " m/s; kick " << damped.kinetic
                                         << " J, damping booked " << damped.damping << " J, friction "
                                         << damped.friction << " J");
  CHECK(damped.speed_after < 1e-3 * 1e-3);
  CHECK(damped.damping == Approx(damped.kinetic).epsilon(0.02));
  CHECK(std::abs(damped.friction) < 0.02 * damped.kinetic);

  // c_t = 1e-3 N s/m, a millionth of the derived 2 zeta sqrt(k_t m)
  // = 3.1e3 N s/m: the spring rings on.
  const Ringing undamped = ring(1e-3);
  INFO("weak c_t: speed after 50 ms " << undamped.speed_after << " m/s");
  CHECK(undamped.speed_after > 0.1 * 1e-3);
}
