// Workspace sizing (ice/workspace.hpp).
#include "ice/workspace.hpp"

namespace ice {

void Workspace::resize(const Model& m) {
  const std::size_t n = m.body_count(), nb = m.beam_count();
  force.assign(n, Vec3::Zero());
  torque.assign(n, Vec3::Zero());
  beam_slot.assign(nb, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  beam_damping_slot.assign(nb, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  beam_energy.assign(nb, 0.0);
  beam_fracture.assign(nb, 0.0);
  rotation.assign(n, Mat3::Identity());
  water_force.assign(n, Vec3::Zero());
  water_torque.assign(n, Vec3::Zero());
  drag_force.assign(n, Vec3::Zero());
  drag_torque.assign(n, Vec3::Zero());
  buoyancy_potential.assign(n, 0.0);
  velocity_mid.assign(n, Vec3::Zero());
  angular_velocity_mid.assign(n, Vec3::Zero());
  kinetic.assign(n, 0.0);
  gravity_potential.assign(n, 0.0);
  failures_this_step = 0;
}

}  // namespace ice
