// The physics stages called by step() in order (src/step.cpp). Each is a
// function in its own file; each writes per-body or per-beam slots only, so
// results do not depend on the thread count.
#pragma once
#include "ice/step.hpp"

namespace ice {
// Loops over fewer items than this run serially: a parallel region costs
// more than it saves on tiny models. Results are identical either way.
// (At 2048 the 1 422-element sheet ran its body stages serially and gained
// nothing from a second thread; at 512 it runs 1.45x faster on two.)
inline constexpr int parallel_threshold = 512;
}  // namespace ice

namespace ice {

void drive_bodies(const Model& m, State& s, Workspace& w);      // drive.cpp
void beam_forces(const Model& m, State& s, Workspace& w);      // beam.cpp (intact beams, failure check)
void cohesive_links(const Model& m, State& s, Workspace& w);   // cohesive.cpp (failed beams, softening)
void water_forces(const Model& m, State& s, Workspace& w);      // water.cpp
void gravity_forces(const Model& m, State& s, Workspace& w);    // gravity.cpp
void gather_forces(const Model& m, State& s, Workspace& w);     // gather.cpp (contacts via gather_contacts)
void integrate_bodies(const Model& m, State& s, Workspace& w);  // integrate.cpp
void record_energy(const Model& m, State& s, Workspace& w);     // record.cpp

}  // namespace ice
