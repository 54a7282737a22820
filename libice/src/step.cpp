// One explicit time step: the stages in a fixed order (docs/theory.md, "The
// step"). Switched-off stages are not called at all.
#include "ice/step.hpp"

#include <chrono>

#include "stages.hpp"

namespace ice {

const char* stage_name(int stage) {
  static const char* names[stage_count] = {"drive", "broadphase", "beams", "cohesive", "contact",
                                           "water", "gravity", "gather", "contact_damping",
                                           "integrate", "record"};
  return stage >= 0 && stage < stage_count ? names[stage] : "?";
}

namespace {

template <class F>
inline void run_stage(Workspace& w, int stage, F&& f) {
  if (!w.profile) {
    f();
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  f();
  w.stage_seconds[stage] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void step(const Model& m, State& s, Workspace& w) {
  if (w.force.size() != static_cast<std::size_t>(m.body_count()) ||
      w.beam_slot.size() != static_cast<std::size_t>(m.beam_count()))
    w.resize(m);
  if (!(m.dt > 0.0)) throw Error("step: the model's time step dt must be > 0");
  const bool water = m.switches.water && m.water.enabled;
  w.failures_this_step = 0;
  run_stage(w, stage_drive, [&] { drive_bodies(m, s, w); });
  if (m.switches.contact)
    run_stage(w, stage_broadphase, [&] {
      book_pending_contact_energy(m, s, w);  // before a rebuild moves the slots; in a run nothing is pending
      broad_phase(m, s, w);
    });
  if (m.beam_count() > 0) {
    run_stage(w, stage_beams, [&] { beam_forces(m, s, w); });
    // Only once some beam has failed (an intact sheet pays nothing).
    if (m.switches.fracture && (s.broken_beams > 0 || w.failures_this_step > 0))
      run_stage(w, stage_cohesive, [&] { cohesive_links(m, s, w); });
  }
  if (m.switches.contact) run_stage(w, stage_contact, [&] { contact_forces(m, s, w); });
  if (water) run_stage(w, stage_water, [&] { water_forces(m, s, w); });
  run_stage(w, stage_gravity, [&] { gravity_forces(m, s, w); });
  run_stage(w, stage_gather, [&] { gather_forces(m, s, w); });
  if (m.switches.contact) run_stage(w, stage_contact_damping, [&] { contact_damping(m, s, w); });
  run_stage(w, stage_integrate, [&] { integrate_bodies(m, s, w); });
  run_stage(w, stage_record, [&] { record_energy(m, s, w); });
  check_finite(m, s, w);
}

}  // namespace ice
