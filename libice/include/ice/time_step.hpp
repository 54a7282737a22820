// The stable time step of a model (docs/theory.md, "Time step"): the beam
// lattice's and the contact springs' limits, and the default step below them.
#pragma once
#include "ice/model.hpp"

namespace ice {

// Largest stable time step for the model [s] (beams, contacts, damping,
// rotations), before the safety factor.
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
// Largest stable time step of the contact springs [s] (no safety factor).
double contact_time_step_limit(const Model& m);
// The safety factor applied to stable_time_step for the default time step.
inline constexpr double time_step_safety_factor = 0.8;
inline double recommended_time_step(const Model& m) { return time_step_safety_factor * stable_time_step(m); }

}  // namespace ice
