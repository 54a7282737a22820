// Head-on impact of two hexagonal ice prisms, face to face, no gravity, no
// water (contact_impact_test.cpp; the run time against error sweep,
// tests/bench/bench_runtime_error.cpp). Frictionless and undamped with the
// plastic limit out of reach, the kinetic energy after separation equals
// the energy before.
#pragma once
#include <cmath>
#include <vector>

#include "verification/contact_support.hpp"

namespace ice::contact_test {

struct Impact {
  double energy_before = 0, energy_after = 0, restitution = 0;
  Vec3 momentum_before = Vec3::Zero(), momentum_after = Vec3::Zero();
  int contact_steps = 0, steps = 0;
  bool touched = false, separated = false;
  double dt = 0;  // [s]
};

// Prisms of circumradius R; time step dt_fraction x the stable (contact)
// limit; skin: the broad phase's Verlet skin [m] (0: derived).
inline Impact impact(double damping_ratio, double dt_fraction = 0.25, double R = 0.1, double skin = 0.0) {
  const double h = 0.045, v0 = 0.5;
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(R * std::cos(pi / 6 + k * pi / 3), R * std::sin(pi / 6 + k * pi / 3));
  const double apothem = R * std::cos(pi / 6);
  Model m = bare_model();
  m.contact.damping_ratio = damping_ratio;
  m.contact.friction_ice_ice = 0.0;
  m.contact.plastic_limit = 1e15;  // elastic: no crushing
  m.contact.skin = skin;
  ConvexPolyhedron p = ConvexPolyhedron::prism(hex, 0.0, h);
  const int a = add_body(m, p, m.ice_density, BodyKind::dynamic, BodyRole::ice);
  const int b = add_body(m, p.transformed(Mat3::Identity(), Vec3(2 * apothem + 1e-4, 0, 0)), m.ice_density,
                         BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  m.dt = dt_fraction * stable_time_step(m);  // no beams: the contact limit
  State s = initial_state(m);
  s.velocity[a] = Vec3(v0, 0, 0);
  Workspace w;
  Impact r;
  r.dt = m.dt;
  r.energy_before = kinetic_energy(m, s, a) + kinetic_energy(m, s, b);
  r.momentum_before = m.mass[a] * s.velocity[a] + m.mass[b] * s.velocity[b];
  for (int i = 0; i < 200000; ++i) {
    step(m, s, w);
    ++r.steps;
    if (!s.contacts.empty()) r.touched = true, ++r.contact_steps;
    if (r.touched && s.contacts.empty()) break;
  }
  r.separated = r.touched && s.contacts.empty();
  r.energy_after = kinetic_energy(m, s, a) + kinetic_energy(m, s, b);
  r.momentum_after = m.mass[a] * s.velocity[a] + m.mass[b] * s.velocity[b];
  r.restitution = (s.velocity[b].x() - s.velocity[a].x()) / v0;
  return r;
}

}  // namespace ice::contact_test
