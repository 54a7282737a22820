// The contact stage's working data, a member of Workspace (ice/workspace.hpp):
// the derived coefficients, the broad phase's candidate pairs and each
// pair's force slot. Written and read by src/contact; public because
// Workspace is, and tests read the slots.
#pragma once
#include <cstdint>
#include <vector>

#include "ice/geometry.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice {

// ContactParams with every 0 ("derive") replaced by its documented rule:
//   k_n = E / h_c, h_c = ice thickness;  k_t = k_n h_c^2 * 2(1-nu)/(2-nu);
//   skin = 0.2 x mean bounding radius of the ice bodies.
// E and nu are the beam material's. normal_damping > 0 overrides the
// damping ratio with a fixed c_n [N s/m^3].
struct ContactCoefficients {
  double normal_stiffness = 0.0;      // k_n [N/m^3]
  double contact_length = 0.0;        // h_c [m]
  double damping_ratio = 0.0;         // zeta [-]
  double normal_damping = 0.0;        // c_n [N s/m^3]; 0: from zeta per pair
  double plastic_limit = 0.0;         // sigma_p [Pa]
  double tangential_stiffness = 0.0;  // k_t [N/m]
  double tangential_damping = 0.0;    // c_t [N s/m]; 0: from zeta per pair
  double friction_ice_ice = 0.0;      // mu, also ice - ice cover
  double friction_ice_structure = 0.0;
  double skin = 0.0;                  // [m]
};
// contact_coefficients(m) in ice/contact.hpp derives them.

// What one pair's force law (pair_force, src/contact/contact.hpp) gives for
// a step, kept in the pair's slot for gathering and the energy ledger.
struct PairForce {
  Vec3 force_b = Vec3::Zero();  // on B at the overlap centroid; A gets -force_b
  double normal = 0.0;          // f_n >= 0 [N]
  double elastic = 0.0;         // k_n (V - V_p) [N]
  Vec3 normal_dir = Vec3::Zero();
  // Energy this step [J]: dissipated by the viscous part, by crushing and by
  // friction slip; stored is the pair's current elastic energy (normal +
  // tangential spring).
  // (damping and friction here use the given relative velocity; the ledger
  // uses record_contact_energy's mid-step velocities instead.)
  double damping = 0.0, plastic = 0.0, friction = 0.0, stored = 0.0;
  Vec3 tangential = Vec3::Zero();     // tangential part of force_b [N]
  Vec3 tangential_damping = Vec3::Zero();  // its dashpot part (0 while sliding) [N]
  double spring_energy_change = 0.0;  // of the tangential spring this step [J]
  double elastic_energy_change = 0.0; // of the normal elastic energy this step [J]
  bool yielded = false;               // k_n V exceeded sigma_p A: crushing this step
  double excess_volume = 0.0;         // V - sigma_p A / k_n when yielded: to be cut off [m^3]
  bool plastic_step = false;          // yielded now or the cut moved at the previous step:
                                      // the ledger books f_el work minus dE_el as crushing
  bool in_contact = false;      // keep the pair's history (V > 0)
};

// Broad-phase candidate: a body pair (a < b) whose skin-inflated AABBs
// overlapped at the last rebuild. beam is the beam joining them or -1;
// while that beam is not broken the pair does not contact.
struct ContactCandidate {
  std::int32_t a = -1, b = -1;
  std::int32_t beam = -1;
};

// Per candidate, written by contact_forces, read by gather_contacts.
struct ContactSlot {
  Vec3 force_b = Vec3::Zero();   // force on b [N]; a gets -force_b
  Vec3 torque_a = Vec3::Zero();  // about a's centroid [N m]
  Vec3 torque_b = Vec3::Zero();
  Vec3 point = Vec3::Zero();     // overlap centroid [m]
  Vec3 arm_a = Vec3::Zero(), arm_b = Vec3::Zero();  // point - centroid of a, b [m]
  Vec3 relative_velocity = Vec3::Zero();            // of b's material w.r.t. a's at the point, lagged [m/s]
  Overlap overlap;               // the elastic overlap (empty for a crushed-only pair)
  PairForce result;              // provisional (lagged damping) after contact_forces, final after contact_damping
  ContactPair history;           // before this step's update until contact_damping updates it
  ContactReference reference;    // the pair's last exact overlap (only with overlap_refresh_steps > 1)
  std::uint8_t active = 0;       // touching this step (force may still be 0)
  // Kept across steps while the candidate list stands: proves cheaply that
  // a crushed pair still overlaps only in crushed volume (geometry.hpp).
  // Scratch: a witness only saves work, results do not depend on it.
  CrushedOnlyWitness witness;
  std::uint8_t witness_wait = 0;  // steps to go before the next search after one found none
  // Chatter watch (diagnostic): the pair's last normal relative speed and
  // for how many steps in a row its sign has flipped (contact/damping.cpp).
  float chatter_speed = 0.0f;
  std::uint8_t chatter_flips = 0;
};

// Contact scratch data, a member of Workspace (not part of a checkpoint:
// everything here is rebuilt from the State, and the cached separating
// planes only reject pairs that are certainly apart, so results do not
// depend on it).
struct ContactWorkspace {
  bool built = false;
  int body_count = 0;
  ContactCoefficients coeff;
  std::vector<Vec3> rebuild_position;     // body positions at the last rebuild
  std::vector<Quat> rebuild_orientation;
  std::vector<ContactCandidate> candidates;  // sorted by (a, b)
  std::vector<Plane> separating_plane;       // per candidate, world frame
  std::vector<std::uint8_t> has_plane;       // per candidate
  std::vector<ContactSlot> slot;             // per candidate
  std::vector<std::uint8_t> slot_active;     // per candidate: slot[k].active, compact (loops over
                                             // candidates read this, not the large slots); 1 = maybe
  std::vector<std::int32_t> history_of;      // per candidate: index in s.contacts or -1
  std::vector<ConvexPolyhedron> world;       // per body, world frame: current for the bodies of this step's live
                                             // candidates (need_world); others keep an older pose
  std::vector<BoundingSphere> world_sphere;  // per body, bounding_sphere(world[i]), kept with it
  std::vector<std::uint8_t> in_candidate;    // per body
  std::vector<std::uint8_t> live;            // per candidate: 0, or 1 + its pair class if it may touch this step
                                             // (not bonded, spheres within reach)
  std::vector<std::int64_t> live_order;      // the live candidates in the order the narrow phase takes them
  std::vector<std::uint8_t> need_world;      // per body: in a live candidate (its world shape is brought up to date)
  // Thread shares (speed only; src/contact/thread_shares.hpp says why):
  // slabs of space, one per thread; a pair belongs to its body a's share,
  // and every per-body and per-pair pass gives each thread its own share.
  int shares = 1;
  int share_age = 0;                            // steps since the shares were assigned
  std::vector<std::uint8_t> body_share;         // per body
  std::vector<std::int32_t> share_bodies;       // the bodies grouped by share, ascending within
  std::vector<std::int32_t> share_body_start;   // shares + 1 offsets into share_bodies
  std::vector<std::int64_t> share_live_start;   // shares + 1 offsets into live_order
  // The active slots of each body, in candidate order (CSR: body i's are
  // body_pairs[body_pair_start[i] .. body_pair_start[i + 1])), so that per-body
  // sums over pairs run in parallel and add in the same order as a serial
  // loop over the candidates. Made by the narrow phase.
  std::vector<std::int32_t> body_pair_start;
  std::vector<std::int64_t> body_pairs;
  std::vector<std::int32_t> body_pair_fill;  // (scratch of the index)
  // The active candidates in candidate order (made with the index): the
  // passes that end in sums over pairs (histories, stored energy, the
  // ledger) run over this list in parallel and add serially, in this order,
  // from the per-pair scratch below.
  std::vector<std::int64_t> active_pairs;
  struct PairEnergy {
    double stored, damping, plastic, friction;  // [J]
    bool plastic_step;
  };
  std::vector<PairEnergy> pair_energy;  // per active pair
  bool energy_pending = false;               // slots' dissipation not yet booked in the ledger
  // Contact damping at the step's time level (contact/damping.cpp): per body.
  std::vector<Vec3> force_without_contacts, torque_without_contacts;  // gathered forces before the contacts
  std::vector<Vec3> mid_velocity, mid_angular_velocity;  // the mid-step velocity estimate [m/s], [rad/s]
  std::vector<std::uint8_t> damped_body;                 // has a damped contact this step (its
                                                         // D = M + dt/2 sum c g g^T is solved)
  // Counters (diagnostics and benchmarks).
  std::int64_t rebuilds = 0;
  std::int64_t sphere_rejects = 0, plane_rejects = 0, clipped = 0, touching = 0;
  std::int64_t witnessed = 0;  // of the clipped: crushed-only pairs proved so by their witness
  std::int64_t predicted = 0;  // of the clipped: overlaps updated from the last exact one (no kernel call)
  // Pairs whose normal relative speed (above chatter_speed_floor) has
  // flipped sign at every one of the last chatter_flip_steps steps: the
  // signature of a contact graph stepped beyond its stable limit
  // (docs/theory.md, "Time step"). This step's count, and the largest so far.
  std::int64_t chattering_pairs = 0, most_chattering_pairs = 0;
};

// The chatter watch's thresholds: a pair chatters when its normal relative
// speed exceeds chatter_speed_floor [m/s] and has changed sign at each of
// chatter_flip_steps consecutive steps. A stable mode turns by less than
// 2 asin(omega dt / 2) < pi per step, so its sign cannot flip at every step
// for long; a mode beyond the limit (omega dt > 2) flips at every step.
inline constexpr double chatter_speed_floor = 1e-4;
inline constexpr int chatter_flip_steps = 8;

}  // namespace ice
