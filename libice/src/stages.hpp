// Every stage function step() calls (src/step.cpp), in the order it calls
// them; only step.cpp includes this. Each stage is a function in its own
// file and writes per-body, per-beam or per-pair slots only, so results do
// not depend on the thread count.
#pragma once
#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/workspace.hpp"

namespace ice {

void drive_bodies(const Model& m, State& s, Workspace& w);                 // physics/drive.cpp
void book_pending_contact_energy(const Model& m, State& s, Workspace& w);  // contact/ledger.cpp (a step whose
                                                                           // record stage did not run)
void broad_phase(const Model& m, State& s, Workspace& w);                  // contact/broad_phase.cpp
void beam_forces(const Model& m, State& s, Workspace& w);       // physics/beam.cpp (intact beams, failure check)
void cohesive_links(const Model& m, State& s, Workspace& w);    // physics/cohesive.cpp (failed beams, softening)
void contact_forces(const Model& m, State& s, Workspace& w);    // contact/narrow_phase.cpp
void water_forces(const Model& m, State& s, Workspace& w);      // physics/water.cpp
void gravity_forces(const Model& m, State& s, Workspace& w);    // physics/gravity.cpp
void gather_forces(const Model& m, State& s, Workspace& w);     // physics/gather.cpp (contacts via gather_contacts)
void contact_damping(const Model& m, State& s, Workspace& w);   // contact/damping.cpp (final contact forces)
void integrate_bodies(const Model& m, State& s, Workspace& w);  // physics/integrate.cpp
void record_energy(const Model& m, State& s, Workspace& w);     // physics/record.cpp (contacts via
                                                                // record_contact_energy)
// Finite-value check of the State (positions, orientations, velocities);
// throws NumericalError naming the first bad body and, when one of its beams
// carries a non-finite force, the beam (check_finite.cpp).
void check_finite(const Model& m, const State& s, const Workspace& w);

}  // namespace ice
