// The contact stages (PHYSICS.md section 5), called by step() in order:
//   stage_broadphase -> stage_contact -> ... -> stage_gather calls gather_contacts.
// Implemented in src/collide (broad phase, pair bookkeeping) and
// src/physics/contact.cpp (forces). Switched off by Switches::contact.
#pragma once
#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice {

struct Workspace;

// Candidate pairs from AABBs with a Verlet skin; rebuilds only when some
// body moved more than half the skin since the last rebuild.
void stage_broadphase(const Model& m, State& s, Workspace& w);
// Contact forces for every candidate pair into per-pair slots, contact
// history update (tangential springs, plastic volume), loads on structures
// (s.structure_force / s.structure_moment) and the contact energy terms.
void stage_contact(const Model& m, State& s, Workspace& w);
// Adds the per-pair contact forces to w.force / w.torque in a fixed order
// (identical results for any thread count).
void gather_contacts(const Model& m, const State& s, Workspace& w);
// Largest stable time step of the contact springs [s] (no safety factor).
double contact_time_step_limit(const Model& m);

}  // namespace ice
