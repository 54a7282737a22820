// One explicit time step: the stages in a fixed order, each a function in
// its own file under src/physics or src/collide (MuJoCo's engine_forward):
//   drive -> broad phase (when the Verlet skin is used up) -> beams & failure
//   -> cohesive links -> contacts -> water -> gravity -> gather per body
//   -> integrate -> record (loads, energies) -> finite-value check.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "ice/contact.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice {

enum Stage : int { stage_drive, stage_broadphase, stage_beams, stage_cohesive, stage_contact, stage_water,
                   stage_gravity, stage_gather, stage_integrate, stage_record, stage_count };
const char* stage_name(int stage);

// Scratch buffers and per-interaction force slots; not part of a checkpoint.
// Forces are written per interaction into slots and then gathered per body
// in a fixed order, so results are identical for any thread count.
struct Workspace {
  std::vector<Vec3> force, torque;            // gathered per body [N], [N m]
  std::vector<std::array<Vec3, 3>> beam_slot; // per beam: force on b (a gets its negative), torque on a, torque on b
  std::array<double, stage_count> stage_seconds{};  // wall time per stage (accumulated)
  bool profile = false;                       // time the stages
  ContactWorkspace contact;                   // broad phase, pair slots (src/collide, physics/contact.cpp)

  // Physics scratch (src/physics), all written per body or per beam and
  // summed in a fixed order.
  std::vector<Mat3> rotation;                   // per body: R(orientation) at the start of the step
  std::vector<std::array<Vec3, 3>> beam_damping_slot;  // per beam: damping force on b, damping torques on a, b
  std::vector<double> beam_energy;              // per beam: stored elastic energy (intact or cohesive) [J]
  std::vector<double> beam_fracture;            // per beam: energy dissipated by softening this step [J]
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

// Thrown by step() when a value becomes non-finite: names the body or beam.
struct NumericalError : Error {
  using Error::Error;
};

void step(const Model& m, State& s, Workspace& w);

// Largest stable time step for the model [s] (beams, contacts, damping,
// rotations), before the safety factor; see docs/theory.md.
double stable_time_step(const Model& m);
// Top of the assembled beam lattice's spectrum (docs/theory.md, "Time
// step"), by the Lanczos method from a fixed random start (Ritz values:
// lower bounds that rise towards the exact values; converged to 1e-9).
struct LatticeSpectrum {
  double omega = 0.0;    // largest eigenfrequency of M^(-1/2) K M^(-1/2) [rad/s]
  double damping = 0.0;  // largest eigenvalue of M^(-1/2) C M^(-1/2) [1/s]
  int iterations = 0;
  // 2 / (sqrt(omega^2 + damping^2/4) + damping/2) [s]; infinite without beams.
  double time_step_limit() const;
};
LatticeSpectrum lattice_spectrum(const Model& m, int max_iterations = 300);
// The safety factor applied to stable_time_step for the default time step.
inline constexpr double time_step_safety_factor = 0.8;
inline double recommended_time_step(const Model& m) { return time_step_safety_factor * stable_time_step(m); }

// Finite-value check of the State (positions, orientations, velocities);
// throws NumericalError naming the first bad body and, when one of its beams
// carries a non-finite force, the beam. step() calls it after each step.
void check_finite(const Model& m, const State& s, const Workspace& w);

}  // namespace ice
