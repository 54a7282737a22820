// Physics stages on tiny models: rigid rotations leave beams unloaded
// (co-rotational frame, also vertical beams), free rotation keeps the unit
// quaternion, the stable time step estimate separates stable from unstable,
// failure criterion, switches.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/mesh.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

using namespace ice;

namespace {

Model pair_model(const Vec3& offset_b, BodyKind kind_a = BodyKind::dynamic) {
  Model m;
  m.switches.gravity = m.switches.water = m.water.enabled = m.switches.contact = m.switches.fracture = false;
  const double h = 0.045;
  add_body(m, ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(h, h, h)), 930, kind_a, BodyRole::ice);
  add_body(m, ConvexPolyhedron::box(offset_b, offset_b + Vec3(h, h, h)), 930, BodyKind::dynamic, BodyRole::ice);
  add_beam(m, 0, 1, rectangular_section(h, h, 0));
  finalize(m);
  m.dt = recommended_time_step(m);
  return m;
}

// The largest body speed over 3 000 steps from s [m/s], infinite if the run
// blows up: bounded when dt is stable, growing without bound when not.
double peak_speed(const Model& m, State s) {
  Workspace w;
  double vmax = 0.0;
  try {
    for (int k = 0; k < 3000; ++k) {
      step(m, s, w);
      for (const Vec3& v : s.velocity) vmax = std::max(vmax, v.norm());
    }
  } catch (const NumericalError&) {
    return INFINITY;
  }
  return vmax;
}

}  // namespace

TEST_CASE("A rigid rotation of a bonded pair, also standing vertical, loads no beam", "[physics][beam]") {
  for (const Vec3 offset : {Vec3(0.045, 0, 0), Vec3(0, 0, 0.045)}) {
    Model m = pair_model(offset);
    State s = initial_state(m);
    Workspace w;
    // Rotate the whole pair by 90 degrees about y around body 0's centroid.
    const Quat q(Eigen::AngleAxisd(0.5 * pi, Vec3::UnitY()));
    s.position[1] = s.position[0] + q * (s.position[1] - s.position[0]);
    s.orientation[0] = s.orientation[1] = q;
    step(m, s, w);
    for (const Vec3& f : w.beam_slot[0]) CHECK(f.norm() < 1e-6);
    CHECK(w.beam_energy[0] < 1e-15);
  }
}

TEST_CASE("A twisted beam carries the torsion moment GJ/L x twist, small and large twists alike", "[physics][beam]") {
  // Each node turns by half the twist relative to the element frame: the
  // rotation-vector logarithm takes its small-angle series below 1e-3 rad
  // and atan2 above, and both must give the exact angle.
  for (const double twist : {2e-4, 1.9e-3, 2.1e-3, 0.02, 0.5}) {
    Model m = pair_model(Vec3(0.045, 0, 0));
    State s = initial_state(m);
    Workspace w;
    s.orientation[1] = Quat(Eigen::AngleAxisd(twist, Vec3::UnitX()));
    step(m, s, w);
    const Vec3 torque_b = w.beam_slot[0][2];
    INFO("twist " << twist << " rad");
    CHECK(std::abs(torque_b.x()) == Approx(m.beam_coef[0].torsion * twist).epsilon(1e-13));
    CHECK(torque_b.x() * twist < 0.0);  // it resists the twist
  }
}

TEST_CASE("Free spin: unit quaternion and kinetic energy kept", "[physics][integrate]") {
  Model m;
  m.switches.gravity = m.switches.water = m.water.enabled = m.switches.contact = false;
  add_body(m, ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(0.3, 0.2, 0.05)), 930, BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  m.dt = 1e-4;
  State s = initial_state(m);
  s.angular_velocity[0] = Vec3(0.3, 2.0, 0.01);  // near the unstable intermediate axis
  Workspace w;
  step(m, s, w);
  const double e0 = s.energy.kinetic;
  for (int k = 0; k < 20000; ++k) step(m, s, w);
  CHECK(std::abs(s.orientation[0].norm() - 1.0) < 1e-12);
  CHECK(std::abs(s.energy.kinetic / e0 - 1.0) < 1e-3);
}

TEST_CASE("Stable time step: 0.9 x limit stays bounded, 1.2 x limit diverges", "[physics][timestep]") {
  // A single beam between two free bodies: the lattice estimate is exact.
  auto peak = [](double factor) -> double {
    Model m = pair_model(Vec3(0.045, 0, 0));
    m.dt = factor * stable_time_step(m);
    State s = initial_state(m);
    s.velocity[1] = Vec3(1e-3, 2e-3, -1e-3);
    s.angular_velocity[1] = Vec3(0.1, -0.2, 0.3);
    return peak_speed(m, s);
  };
  CHECK(peak(0.9) < 0.01);
  CHECK(peak(1.2) > 1.0);
}

TEST_CASE("Stable time step of a floating CVT sheet: tight, 0.9 x stays bounded, 1.15 x diverges", "[physics][timestep]") {
  // The assembled lattice's estimate (Lanczos) is close to the real limit,
  // unlike a per-beam bound: just above it the sheet blows up.
  MeshOptions o;
  o.thickness = 0.045;
  o.elements = 120;
  o.seed = 3;
  const SheetMesh mesh = make_sheet_mesh(rect_outline(1.5, 3.0), o);
  Model base;
  base.switches.fracture = base.switches.contact = false;
  const double draft = base.ice_density / base.water.density * o.thickness;
  for (int i = 0; i < mesh.cell_count(); ++i)
    add_body(base, ConvexPolyhedron::prism(mesh.cells[i], -draft, o.thickness - draft), base.ice_density,
             BodyKind::dynamic, BodyRole::ice);
  for (int k = 0; k < mesh.beam_count(); ++k) add_beam(base, mesh.beam_cells[k][0], mesh.beam_cells[k][1], mesh.beam_section(k));
  finalize(base);
  const double limit = stable_time_step(base);
  auto peak = [&](double factor) -> double {
    Model m = base;
    m.dt = factor * limit;
    State s = initial_state(m);
    for (int i = 0; i < m.body_count(); ++i) {  // a deterministic, mode-rich kick
      s.velocity[i] = 1e-3 * Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1.0));
      s.angular_velocity[i] = 0.1 * Vec3(std::cos(0.9 * i), std::sin(1.7 * i), std::cos(3.1 * i));
    }
    return peak_speed(m, s);
  };
  CHECK(peak(0.9) < 0.01);
  CHECK(peak(1.15) > 1.0);
}

TEST_CASE("Mixed-mode failure criterion", "[physics][failure]") {
  BeamMaterial mat;
  CHECK(mixed_mode_failure({40e3, 0.0}, mat) == Approx(1.0));
  CHECK(mixed_mode_failure({0.0, 40e3}, mat) == Approx(1.0));
  CHECK(mixed_mode_failure({20e3, 20e3}, mat) == Approx(0.75));
  CHECK(mixed_mode_failure({-40e3, 40e3}, mat) < 1.0);  // compression raises the shear strength
}

TEST_CASE("Switched-off stages are not run", "[physics][switches]") {
  Model m = pair_model(Vec3(0.045, 0, 0));
  State s = initial_state(m);
  Workspace w;
  w.profile = true;
  for (int k = 0; k < 10; ++k) step(m, s, w);
  CHECK(w.stage_seconds[stage_water] == 0.0);
  CHECK(w.stage_seconds[stage_cohesive] == 0.0);
  CHECK(w.stage_seconds[stage_contact] == 0.0);
  CHECK(w.stage_seconds[stage_beams] > 0.0);
}
