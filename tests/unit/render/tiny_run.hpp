// The tiny scene as an icesim run file (through RunWriter), with frames in
// which the riding-up fragment slides down, the sheet moves in -x and beams
// break one after another.
#pragma once
#include <string>

#include "ice/run_file.hpp"
#include "ice/state.hpp"
#include "tiny_scene.hpp"

namespace ice::render::test {

inline Model tiny_model(const TinyScene& t) {
  Model m;
  const int n = t.scene.body_count();
  for (int i = 0; i < n; ++i) {
    m.shape.push_back(t.scene.shapes[i]);
    const bool ice = t.scene.roles[i] == BodyRole::ice;
    m.mass.push_back(ice ? 5.0 : 0.0);
    m.inv_mass.push_back(ice ? 0.2 : 0.0);
    m.kind.push_back(ice ? BodyKind::dynamic : BodyKind::fixed);
    m.role.push_back(t.scene.roles[i]);
    m.structure_of.push_back(t.scene.roles[i] == BodyRole::structure ? 0 : -1);
    m.initial_position.push_back(t.frame.position[i]);
    m.inertia.push_back(ice ? Mat3(Mat3::Identity() * 0.1) : Mat3(Mat3::Zero()));
    m.inv_inertia.push_back(ice ? Mat3(Mat3::Identity() * 10.0) : Mat3(Mat3::Zero()));
    m.volume.push_back(0.01);
    m.radius.push_back(0.3);
  }
  for (const auto& b : t.scene.beams) {
    Beam beam;
    beam.a = b[0];
    beam.b = b[1];
    beam.section.length = 0.34;
    m.beams.push_back(beam);
  }
  Structure s;
  s.name = "plane";
  s.width = 1.4;
  for (int i = 0; i < n; ++i)
    if (t.scene.roles[i] == BodyRole::structure) s.bodies.push_back(i);
  m.structures.push_back(s);
  return m;
}

// Writes `frames` frames 0.5 s apart (and load samples 0.1 s apart) to path.
inline void write_tiny_run(const std::string& path, int frames = 6) {
  TinyScene t = tiny_scene();
  Model m = tiny_model(t);
  RunWriter w(path, m, R"({"water": {"enabled": true, "surface_z": 0.0}})");
  State s;
  const int n = m.body_count();
  s.position = t.frame.position;
  s.orientation = t.frame.orientation;
  s.velocity = t.frame.velocity;
  s.angular_velocity.assign(n, Vec3::Zero());
  s.damage.assign(m.beams.size(), 0.0);
  s.bond.assign(m.beams.size(), BondState::intact);
  s.structure_force.assign(1, Vec3::Zero());
  s.structure_moment.assign(1, Vec3::Zero());
  for (int k = 0; k < frames * 5; ++k) {
    s.time = 0.1 * k;
    s.pushed_length = 0.05 * s.time;
    s.structure_force[0] = Vec3(-(100 * s.time + 30 * std::sin(4 * s.time)), 0, -20 * s.time);
    if (k % 5 == 0) {
      for (int i = 0; i < 10; ++i) s.position[i] = t.frame.position[i] + Vec3(-s.pushed_length, 0, 0);
      s.position[10] = t.frame.position[10] + Vec3(0.04 * s.time, 0, -0.05 * s.time);
      s.velocity[10] = Vec3(0.04, 0, -0.05 * (1 + s.time));
      for (size_t b = 0; b < s.damage.size(); ++b) s.damage[b] = std::min(1.0, std::max(0.0, s.time - 0.3 * b));
      w.write_frame(m, s);
    }
    w.write_sample(m, s);
  }
  w.set_status("complete");
  w.close();
}

}  // namespace ice::render::test
