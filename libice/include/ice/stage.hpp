// The stages of one time step, in the order step() runs them (src/step.cpp);
// Workspace::stage_seconds is indexed by them.
#pragma once

namespace ice {

enum Stage : int { stage_drive, stage_broadphase, stage_beams, stage_cohesive, stage_contact, stage_water,
                   stage_gravity, stage_gather, stage_contact_damping, stage_integrate, stage_record, stage_count };
const char* stage_name(int stage);

}  // namespace ice
