// Scratch buffers and per-interaction force slots of the step, every stage's
// working data (MuJoCo's mjData scratch); not part of a checkpoint.
// Forces are written per interaction into slots and then gathered per body
// in a fixed order, so results are identical for any thread count.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "ice/contact_workspace.hpp"
#include "ice/model.hpp"
#include "ice/stage.hpp"

namespace ice {

struct Workspace {
  std::vector<Vec3> force, torque;            // gathered per body [N], [N m]
  std::vector<std::array<Vec3, 3>> beam_slot; // per beam: force on b (a gets its negative), torque on a, torque on b
  std::array<double, stage_count> stage_seconds{};  // wall time per stage (accumulated)
  bool profile = false;                       // time the stages
  ContactWorkspace contact;                   // broad phase, pair slots (src/contact)

  // Physics scratch (src/physics), all written per body or per beam and
  // summed in a fixed order.
  std::vector<Mat3> rotation;                   // per body: R(orientation) at the start of the step
  std::vector<std::array<Vec3, 3>> beam_damping_slot;  // per beam: damping force on b, damping torques on a, b
  std::vector<double> beam_energy;              // per beam: stored elastic energy (intact or cohesive) [J]
  std::vector<double> beam_fracture;            // per beam: energy dissipated by softening this step [J]
  std::vector<std::int32_t> intact_beams;       // the beams intact at the start of the step, ascending (beam_forces)
  std::vector<Vec3> water_force, water_torque;  // per body: buoyancy + drag
  std::vector<Vec3> drag_force, drag_torque;    // per body: drag alone (ledger)
  std::vector<double> buoyancy_potential;       // per body [J]
  std::vector<Vec3> velocity_mid, angular_velocity_mid;  // per body: mean of the velocities before and after integrate
  // Per body, at the step's time level t_n (positions before the update,
  // the mean velocities): kinetic energy and gravity potential [J].
  std::vector<double> kinetic, gravity_potential;
  std::int64_t failures_this_step = 0;          // beams that failed (intact -> cohesive) in this step
  void resize(const Model& m);
};

}  // namespace ice
