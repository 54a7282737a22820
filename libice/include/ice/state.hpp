// The State: everything that changes during a run (MuJoCo's mjData). The
// persistent part is what a checkpoint stores; a run resumed from it
// continues bit for bit. Scratch buffers live in Workspace (workspace.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "ice/types.hpp"

namespace ice {

struct Model;

enum class BondState : std::uint8_t { intact = 0, cohesive = 1, broken = 2 };

// Per contact pair history, kept across steps and broad-phase rebuilds.
// Sorted by (a, b), a < b.
struct ContactPair {
  std::int32_t a = -1, b = -1;
  Vec3 tangential_spring = Vec3::Zero();  // elastic tangential displacement x k_t [N]
  double plastic_volume = 0.0;            // V_p [m^3]
  double previous_volume = 0.0;           // V at the previous step (for dV/dt) [m^3]
  double previous_area = 0.0;             // contact area |S| at the previous step [m^2]
  double elastic_energy = 0.0;            // stored normal elastic energy of the pair [J]
  // Crushing cut (docs/theory.md, "Contact"): the crushed body (0: a, 1: b,
  // -1: none) is clipped by the plane cut_normal . x <= cut_offset, in that
  // body's frame (centroid origin), while the pair touches.
  std::int8_t cut_body = -1;
  Vec3 cut_normal = Vec3::Zero();
  double cut_offset = 0.0;
  bool cut_moved = false;                 // the cut moved at the previous step
  bool touching = false;
};

// A crushed pair's last exact overlap, for the steps that update it from
// the bodies' motion (ContactParams::overlap_refresh_steps > 1;
// docs/theory.md, "Overlaps between exact steps"): steps since it (-1:
// none, the next overlap is exact), its volume, area vector S_A (its
// length is the area), area moment M_A and the OverlapMoments G_A and H_A
// (world frame), its centroid in a's and b's body frames and the bodies'
// orientations then. Apart from ContactPair so that runs
// with every overlap exact do not carry it.
struct ContactReference {
  // (ordered so that the quaternions' alignment costs no padding)
  Quat orientation_a = Quat::Identity(), orientation_b = Quat::Identity();
  Mat3 translation_moment = Mat3::Zero();  // G_A [m^3]
  Mat3 rotation_moment = Mat3::Zero();     // H_A [m^4]
  Vec3 area_vector = Vec3::Zero();         // [m^2]
  Vec3 area_moment = Vec3::Zero();         // [m^3]
  Vec3 point_a = Vec3::Zero(), point_b = Vec3::Zero();  // [m]
  double volume = 0.0;                     // [m^3]
  std::int32_t steps_since_exact = -1;
};

// Energy ledger [J]: stored terms are current values, dissipated and work
// terms are cumulative since t = 0. residual = input work - (stored change +
// dissipated); docs/theory.md defines each term.
struct EnergyLedger {
  double kinetic = 0.0;
  double gravity_potential = 0.0;
  double buoyancy_potential = 0.0;  // potential of the buoyancy field (stored)
  double beam_elastic = 0.0;
  double cohesive_elastic = 0.0;
  double contact_elastic = 0.0;
  double beam_damping = 0.0;        // dissipated
  double fracture = 0.0;            // dissipated in cohesive softening
  double drag = 0.0;                // dissipated by water drag
  double contact_damping = 0.0;     // dissipated
  double contact_plastic = 0.0;     // dissipated by crushing
  double friction = 0.0;            // dissipated
  double driven_work = 0.0;         // work done by the driven boundary (input)
  double external_work = 0.0;       // work of State::external_force (input)
  double residual = 0.0;
};

struct State {
  double time = 0.0;          // [s]
  std::int64_t step = 0;

  // Bodies.
  std::vector<Vec3> position;          // centroid [m]
  std::vector<Quat> orientation;       // body -> world
  std::vector<Vec3> velocity;          // [m/s]
  std::vector<Vec3> angular_velocity;  // world frame [rad/s]

  // Beams: state, damage in [0, 1] (1 = fully broken) and the cohesive
  // link's data (opening at failure, force at failure, max opening).
  std::vector<BondState> bond;
  std::vector<double> damage;
  std::vector<std::array<double, 6>> cohesive;  // stage-defined, see physics/cohesive.cpp
  std::int64_t broken_beams = 0;

  std::vector<ContactPair> contacts;
  // One per contact pair, in the same order, when
  // ContactParams::overlap_refresh_steps > 1; else empty.
  std::vector<ContactReference> contact_references;

  // Loads on each structure (sum of contact forces on its bodies) [N], [N m]
  std::vector<Vec3> structure_force;
  std::vector<Vec3> structure_moment;  // about the world origin

  // Optional external forces at the body centroids [N] (test loads, user
  // loads); empty means none. Their work is EnergyLedger::external_work.
  std::vector<Vec3> external_force;
  std::vector<Vec3> external_torque;  // optional, about the centroids [N m]; empty means none

  double pushed_length = 0.0;  // L: displacement of the driven boundary [m]
  EnergyLedger energy;
};

// State at t = 0: bodies at rest at their initial positions, all beams intact.
State initial_state(const Model& m);

}  // namespace ice
