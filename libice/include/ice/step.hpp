// One explicit time step: the stages in a fixed order, each a function in
// its own file under src/physics or src/contact, called from src/step.cpp
// (MuJoCo's engine_forward):
//   drive -> contact ledger and broad phase (when the Verlet skin is used up)
//   -> beams & failure -> cohesive links -> contacts -> water -> gravity
//   -> gather per body -> contact damping at the step's time level
//   -> integrate -> record (loads, energies)
//   -> finite-value check.
// The time step's size: ice/time_step.hpp.
#pragma once
#include "ice/model.hpp"
#include "ice/stage.hpp"
#include "ice/state.hpp"
#include "ice/workspace.hpp"

namespace ice {

// Thrown by step() when a value becomes non-finite: names the body or beam.
struct NumericalError : Error {
  using Error::Error;
};

void step(const Model& m, State& s, Workspace& w);

}  // namespace ice
