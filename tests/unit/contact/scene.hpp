// Small scenes for the contact unit tests, built by hand (no finalize) so
// the contact code is tested on its own.
#pragma once
#include <cmath>

#include "contact/contact.hpp"
#include "ice/geometry.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/time_step.hpp"
#include "ice/workspace.hpp"

namespace ice::test {

inline int put_body(Model& m, State& s, const ConvexPolyhedron& world, double density, BodyKind kind, BodyRole role,
                    int structure = -1) {
  const MassProperties mp = mass_properties(world);
  m.shape.push_back(world.transformed(Mat3::Identity(), -mp.centroid));
  const bool moving = kind == BodyKind::dynamic;
  const double mass = kind == BodyKind::fixed ? 0.0 : density * mp.volume;
  m.mass.push_back(mass);
  m.inv_mass.push_back(moving ? 1.0 / mass : 0.0);
  m.inertia.push_back(density * mp.inertia);
  m.inv_inertia.push_back(moving ? Mat3((density * mp.inertia).inverse()) : Mat3::Zero());
  m.volume.push_back(mp.volume);
  double r = 0.0;
  for (const Vec3& v : m.shape.back().vertices) r = std::max(r, v.norm());
  m.radius.push_back(r);
  m.initial_position.push_back(mp.centroid);
  m.kind.push_back(kind);
  m.role.push_back(role);
  m.structure_of.push_back(structure);
  s.position.push_back(mp.centroid);
  s.orientation.push_back(Quat::Identity());
  s.velocity.push_back(Vec3::Zero());
  s.angular_velocity.push_back(Vec3::Zero());
  return m.body_count() - 1;
}

inline void size_workspace(const Model& m, Workspace& w) {
  w.force.assign(m.body_count(), Vec3::Zero());
  w.torque.assign(m.body_count(), Vec3::Zero());
}

}  // namespace ice::test
