// A hand-built Model (no add_body/finalize) for I/O tests: two unit boxes
// joined by one beam, plus one fixed structure box.
#pragma once
#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice::test {

inline ConvexPolyhedron unit_box(double s) {
  ConvexPolyhedron p;
  for (int k = 0; k < 8; ++k) p.vertices.emplace_back((k & 1 ? s : -s), (k & 2 ? s : -s), (k & 4 ? s : -s));
  p.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const Vec3 n[6] = {-Vec3::UnitZ(), Vec3::UnitZ(), -Vec3::UnitY(), Vec3::UnitY(), -Vec3::UnitX(), Vec3::UnitX()};
  for (const auto& v : n) p.planes.push_back(Plane{v, s});
  return p;
}

inline Model tiny_model() {
  Model m;
  const double half[3] = {0.5, 0.5, 0.25};
  for (int i = 0; i < 3; ++i) {
    m.shape.push_back(unit_box(half[i]));
    const double V = 8 * half[i] * half[i] * half[i];
    m.volume.push_back(V);
    m.mass.push_back(i < 2 ? 930.0 * V : 0.0);
    m.inv_mass.push_back(i < 2 ? 1.0 / (930.0 * V) : 0.0);
    m.inertia.push_back(Mat3::Identity() * (i + 1.0));
    m.inv_inertia.push_back(Mat3::Identity() / (i + 1.0));
    m.radius.push_back(std::sqrt(3.0) * half[i]);
    m.initial_position.push_back(Vec3(1.0 + 1.0 * i, 0.0, -0.4));
    m.kind.push_back(i == 0 ? BodyKind::dynamic : i == 1 ? BodyKind::driven : BodyKind::fixed);
    m.role.push_back(i < 2 ? BodyRole::ice : BodyRole::structure);
    m.structure_of.push_back(i < 2 ? -1 : 0);
  }
  Beam b;
  b.a = 0;
  b.b = 1;
  b.section = rectangular_section(1.0, 1.0, 1.0);
  b.section.length = 1.0;
  m.beams.push_back(b);
  Structure s;
  s.name = "plane";
  s.bodies = {2};
  s.width = 4.6;
  m.structures.push_back(s);
  finalize(m);  // the derived arrays (beam ends, flat shapes) that the writer's loads need
  m.dt = 1e-3;
  return m;
}

// A state with distinct, non-round values in every field.
inline State tiny_state(const Model& m, int k) {
  State s;
  s.time = 0.001 * k + 1e-7;
  s.step = k;
  for (int i = 0; i < m.body_count(); ++i) {
    s.position.push_back(m.initial_position[static_cast<size_t>(i)] + Vec3(0.1 * k, 0.01 * i, 1.0 / 3.0));
    s.orientation.push_back(Quat(Eigen::AngleAxisd(0.1 * k + i, Vec3(1, 2, 3).normalized())));
    s.velocity.push_back(Vec3(-0.05, 0.001 * k, 0.3 * i));
    s.angular_velocity.push_back(Vec3(0.2 * k, -1.0 / 7.0, i));
  }
  s.bond = {BondState::cohesive};
  s.damage = {0.125 * k};
  s.cohesive = {{1.0 / 3, 2.0, 3.0, 4.0, 5.0, 6.0}};
  s.broken_beams = k / 2;
  s.structure_force = {Vec3(-100.0 * k, 1.5, 7.25)};
  s.structure_moment = {Vec3(1.0, -2.0 * k, 3.0)};
  s.pushed_length = 0.05 * s.time;
  s.energy.kinetic = 1.0 + k;
  s.energy.driven_work = 2.0 * k;
  s.energy.residual = 1e-9 * k;
  ContactPair c;
  c.a = 0;
  c.b = 2;
  c.tangential_spring = Vec3(1e-3, 2e-3, -1.0 / 3.0);
  c.plastic_volume = 1e-9 * k;
  c.previous_volume = 2e-9;
  c.touching = true;
  s.contacts = {c};
  return s;
}

}  // namespace ice::test
