// The contact pipeline (docs/theory.md, "Contact"), one file a phase:
//   ledger.cpp         book_contact_energy: the last step's dissipation, before
//                      the slots are overwritten (stage_broadphase)
//   broad_phase.cpp    candidate pairs from AABBs with a Verlet skin (stage_broadphase)
//   narrow_phase.cpp   contact_forces: history match, cull, exact overlaps,
//                      provisional forces (stage_contact)
//   force_law.cpp      pair_force: one pair's normal, viscous and friction force
//   crush.cpp          crush: moves a crushed body's cut plane to the plastic cap
//   gather.cpp         gather_contacts: the slots into per-body forces (stage_gather)
//   damping.cpp        contact_damping: the dashpots at the step's mid-velocity,
//                      final forces, histories, structure loads (stage_contact_damping)
//   ledger.cpp         record_contact_energy: this step's dissipation (stage_record)
//   coefficients.cpp   contact_coefficients, pair_friction
//   thread_shares.cpp  assign_thread_shares: which thread takes which bodies
//                      and pairs in the passes above (speed only)
// Switched off by Switches::contact. (The functions are not named
// stage_broadphase / stage_contact because the Stage enumerators carry
// those names in the same namespace.)
#pragma once
#include <vector>

#include "ice/contact.hpp"
#include "ice/geometry.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/workspace.hpp"

namespace ice {

// Books the pending dissipation of the last contact_forces call, if any,
// with the velocities the State has now (one step late): for a step whose
// record stage did not run (tests that call the stages themselves). A run
// of step() books it in the record stage, so this finds nothing pending.
// Call before broad_phase, which may rebuild the slots.
void book_pending_contact_energy(const Model& m, State& s, Workspace& w);
// Candidate pairs from AABBs with a Verlet skin; rebuilds only when some
// body moved more than half the skin since the last rebuild.
void broad_phase(const Model& m, State& s, Workspace& w);
// Force a broad-phase rebuild at the next broad_phase (after a restart
// or an external change of positions).
void invalidate_broadphase(ContactWorkspace& cw);

// Overlaps and provisional contact forces (dashpots at the lagged
// velocity) for every candidate pair into per-pair slots, and the crushing
// cuts. Needs the broad phase built (broad_phase) and the last call's
// dissipation booked (record_contact_energy or book_pending_contact_energy).
// contact_damping then makes the final forces, the history update
// (tangential springs, plastic volume), the loads on structures
// (s.structure_force / s.structure_moment) and the stored contact energy.
void contact_forces(const Model& m, State& s, Workspace& w);
// After gather: estimates the step's mid velocities with the contact
// dashpots taken implicitly, evaluates every touching pair again with them
// (final forces, history update), puts the final forces in w.force /
// w.torque, and takes the loads on structures and the stored contact
// energy from them (damping.cpp).
void contact_damping(const Model& m, State& s, Workspace& w);
// contact_forces then contact_damping with the contacts as the bodies' only
// forces (w.force / w.torque end up holding the final contact forces): the
// contact stages on their own, for tests and benchmarks that run no other
// force stage.
void contact_pipeline(const Model& m, State& s, Workspace& w);

// Adds the per-pair contact forces to w.force / w.torque in a fixed order
// (identical results for any thread count).
void gather_contacts(const Model& m, const State& s, Workspace& w);

// Adds this step's contact dissipation to s.energy (contact_damping,
// contact_plastic, friction) from the per-pair forces and the mean of the
// velocities before and after integration (w.velocity_mid,
// w.angular_velocity_mid): the work the integrator really did, less what
// the pair's springs stored. Call after integration, before the ledger
// residual; step() calls it in the record stage.
void record_contact_energy(const Model& m, State& s, Workspace& w);
// Books the pending dissipation of the last contact_forces call with the
// relative velocities v_rel_mid = (v_rel used by the force + v_rel from the
// given velocities) / 2, or the given ones when they are the mid-step ones.
void book_contact_energy(const Model& m, State& s, ContactWorkspace& cw, const std::vector<Vec3>& velocity,
                         const std::vector<Vec3>& angular_velocity, bool velocities_are_mid);

// Friction coefficient of a body pair: ice_structure when either body is a
// structure, otherwise ice_ice (ice - ice and ice - ice cover).
double pair_friction(const Model& m, const ContactCoefficients& c, int a, int b);
// Reduced mass of a body pair for the derived dashpots [kg]: fixed bodies
// count as infinitely heavy, driven ones with their own mass.
double pair_reduced_mass(const Model& m, int a, int b);
// The pair's viscous coefficients [N s/m]: normal c_n A, or derived
// 2 zeta sqrt(k_n A m_r) (the damping ratio of the linearised spring k_n A
// with the reduced mass m_r); tangential c_t, or derived 2 zeta sqrt(k_t m_r).
double normal_damping_coefficient(const ContactCoefficients& c, double area, double reduced_mass);
double tangential_damping_coefficient(const ContactCoefficients& c, double reduced_mass);

// One pair's force law, separated from the bookkeeping so it can be tested
// on its own. Inputs: the elastic overlap of A and B (the overlap with the
// crushed body's cut applied; n = S_A/|S_A| points from A into B), the
// relative velocity of B's material with respect to A's at the overlap
// centroid, the pair's reduced mass, the friction coefficient, the time step
// and the pair's history (updated in place). When k_n V exceeds sigma_p A
// the force is capped and excess_volume says how much to crush: the narrow
// phase then moves the crushed body's cut plane (ContactPair::cut_*) so that
// k_n V = sigma_p A at the next step. Crushing is thus a body-fixed
// blunting of the crushed body, irreversible, and the elastic part stays a
// volume contact between two convex bodies (docs/theory.md, "Contact").
PairForce pair_force(const ContactCoefficients& c, const Overlap& o, const Vec3& relative_velocity,
                     double reduced_mass, double friction, double dt, ContactPair& history);
// The same with the dashpots taken at damping_velocity (the relative
// velocity at the step's time level, estimated by contact_damping) while
// the tangential spring moves by relative_velocity dt (the lagged velocity
// of the leapfrog, the displacement of the last step).
PairForce pair_force(const ContactCoefficients& c, const Overlap& o, const Vec3& relative_velocity,
                     const Vec3& damping_velocity, double reduced_mass, double friction, double dt,
                     ContactPair& history);

// Moves the crushed body's cut plane (h.cut_*) to where the elastic overlap
// left is at the plastic cap, after a step where pair_force yielded
// (crush.cpp). elastic: the pair's elastic overlap this step; yield_depth
// = sigma_p / k_n.
void crush(const Model& m, const State& s, const ConvexPolyhedron& wa, const ConvexPolyhedron& wb,
           const BoundingSphere& sa, const BoundingSphere& sb, const Overlap& elastic, double yield_depth,
           ContactPair& h);

}  // namespace ice
