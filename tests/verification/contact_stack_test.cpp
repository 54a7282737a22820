// Resting contact (docs/theory.md, "Contact" and "Water"): an ice block resting on a
// floating ice slab settles into static equilibrium (all speeds below
// 1e-6 m/s within a few seconds) with the contact force equal to the
// block's weight (0.5 %), and the slab floats at the draft of both masses.
#include <catch2/catch.hpp>

#include "contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

TEST_CASE("contact: block resting on a floating slab reaches static equilibrium") {
  Model m = bare_model();
  m.switches.gravity = true;
  m.switches.water = true;
  m.water.enabled = true;
  const double rho = m.ice_density, rho_w = m.water.density, g = m.gravity;
  const double S = 1.0, H = 0.1;    // slab: 1 m x 1 m x 0.1 m
  const double b = 0.2, hb = 0.1;   // block: 0.2 m x 0.2 m x 0.1 m
  const double m_slab = rho * S * S * H, m_block = rho * b * b * hb;
  // The slab starts at the draft of both masses, the block just touching it
  // (no overlap): it sinks into its contact overlap m_block g / (k_n b^2)
  // by itself, and the contact damping must bring it to rest.
  const double draft = (m_slab + m_block) / (rho_w * S * S);
  REQUIRE(draft < H);
  const double top = H - draft;
  const int slab = add_body(m, ConvexPolyhedron::box(Vec3(-S / 2, -S / 2, -draft), Vec3(S / 2, S / 2, top)), rho,
                            BodyKind::dynamic, BodyRole::ice);
  const int block = add_body(m, ConvexPolyhedron::box(Vec3(-b / 2, -b / 2, top), Vec3(b / 2, b / 2, top + hb)), rho,
                             BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  State s = initial_state(m);
  Workspace w;
  const int steps = static_cast<int>(3.0 / m.dt);
  for (int i = 0; i < steps; ++i) step(m, s, w);
  const double speed = std::max({s.velocity[slab].norm(), s.velocity[block].norm(),
                                  0.5 * S * s.angular_velocity[slab].norm(), b * s.angular_velocity[block].norm()});
  INFO("largest speed after 3 s: " << speed << " m/s");
  CHECK(speed < 1e-6);
  const Vec3 f = contact_force_on(w, block);
  INFO("contact force " << f.transpose() << ", weight " << m_block * g);
  CHECK(f.z() == Approx(m_block * g).epsilon(0.005));
  CHECK(std::hypot(f.x(), f.y()) < 1e-3 * m_block * g);
  CHECK(s.position[slab].z() == Approx(m.initial_position[slab].z()).margin(1e-4));
}
