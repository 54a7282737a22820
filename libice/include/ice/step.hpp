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
  std::vector<std::array<Vec3, 4>> beam_slot; // per beam: force/torque on a, force/torque on b
  std::array<double, stage_count> stage_seconds{};  // wall time per stage (accumulated)
  bool profile = false;                       // time the stages
  ContactWorkspace contact;                   // broad phase, pair slots (src/collide, physics/contact.cpp)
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

}  // namespace ice
