// Helpers for the contact verification tests (tests/verification/contact_*.cpp):
// models built with add_body / finalize / initial_state and run with step().
#pragma once
#include <cmath>
#include <string>

#include "ice/contact.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

namespace ice::contact_test {

// A model with everything off but contact (each test switches on what it needs).
inline Model bare_model() {
  Model m;
  m.switches.gravity = false;
  m.switches.water = false;
  m.switches.fracture = false;
  m.water.enabled = false;
  return m;
}

inline int add_structure(Model& m, const ConvexPolyhedron& shape, const std::string& name, StructureType type,
                         BodyRole role = BodyRole::structure) {
  const int body = add_body(m, shape, 1.0, BodyKind::fixed, role);
  m.structures.push_back(Structure{name, type, {body}, 1.0});
  m.structure_of[body] = static_cast<int>(m.structures.size()) - 1;
  return body;
}

// Kinetic energy of a body (translation + rotation) [J].
inline double kinetic_energy(const Model& m, const State& s, int i) {
  const Mat3 R = s.orientation[i].toRotationMatrix();
  const Mat3 I = R * m.inertia[i] * R.transpose();
  return 0.5 * m.mass[i] * s.velocity[i].squaredNorm() + 0.5 * s.angular_velocity[i].dot(I * s.angular_velocity[i]);
}

// Sum of this step's contact forces on body i (from the per-pair slots).
inline Vec3 contact_force_on(const Workspace& w, int i) {
  Vec3 f = Vec3::Zero();
  const ContactWorkspace& cw = w.contact;
  for (std::size_t k = 0; k < cw.candidates.size(); ++k) {
    if (!cw.slot[k].active) continue;
    if (cw.candidates[k].b == i) f += cw.slot[k].force_b;
    if (cw.candidates[k].a == i) f -= cw.slot[k].force_b;
  }
  return f;
}

}  // namespace ice::contact_test
