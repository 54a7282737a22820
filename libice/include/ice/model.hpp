// The Model: everything about a simulation that does not change during a run
// (shapes, masses, beams, materials, scene, switches). Built once from a case
// and a mesh, then passed as const to every stage (MuJoCo's mjModel).
//
// Conventions: every body's shape is stored in its body frame, with the
// centroid at the origin and the axes equal to the world axes at t = 0, so
// every body starts with the identity orientation. Ice elements come first
// (body i = mesh cell i), then ice cover blocks, then structure parts.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ice/geometry.hpp"
#include "ice/mesh.hpp"
#include "ice/types.hpp"

namespace ice {

struct State;

enum class BodyKind : std::uint8_t { dynamic = 0, driven = 1, fixed = 2 };
enum class BodyRole : std::uint8_t { ice = 0, ice_cover = 1, structure = 2 };

// Beam (lattice) material, docs/theory.md, "Beams" and "Failure and cohesive softening".
struct BeamMaterial {
  double youngs_modulus = 70e6;    // E [Pa]
  double poisson_ratio = 0.3;      // nu [-]
  double damping_ratio = 0.75;     // zeta, of each beam's axial mode with the pair's reduced mass [-]
  double tensile_strength = 40e3;  // sigma_t [Pa]
  double shear_strength = 40e3;    // tau_s [Pa]
  double fracture_energy = 18.0;   // G_f [J/m^2]
  bool calibrate = false;          // scale beam moduli so the lattice's plate stiffness matches E, nu
};

// Contact, docs/theory.md, "Contact". Zero means "derive from the material" by
// the documented rule (docs/theory.md): k_n = E / contact_length, etc.
struct ContactParams {
  double normal_stiffness = 0.0;      // k_n [N/m^3]; 0: E / contact_length
  double contact_length = 0.0;        // h_c [m]; 0: ice thickness
  double damping_ratio = 0.75;        // of the pair's critical damping [-]
  double normal_damping = 0.0;        // c_n [N s/m^3]; 0: from damping_ratio per pair (docs/theory.md)
  double plastic_limit = 40e3;        // sigma_p [Pa]
  double tangential_stiffness = 0.0;  // k_t [N/m]; 0: derived (docs/theory.md)
  double tangential_damping = 0.0;    // c_t [N s/m]; 0: 2 zeta sqrt(k_t m_r) per pair (docs/theory.md)
  double friction_ice_ice = 0.34;     // mu [-]
  double friction_ice_structure = 0.07;
  double skin = 0.0;                  // Verlet skin [m]; 0: derived from element size
  // A crushed pair's exact overlap is computed at least every this many
  // steps; in between it is updated to first order in the bodies' motion
  // (docs/theory.md, "Overlaps between exact steps"). 1: exact every step;
  // above 1 experimental (stacks do not settle yet).
  int overlap_refresh_steps = 1;
};

struct WaterParams {
  bool enabled = true;
  double density = 1000.0;         // rho_w [kg/m^3]
  double drag_coefficient = 1.0;   // C_d [-]
  double surface_z = 0.0;          // [m]
};

// Stages a scene does not have are switched off and cost nothing.
struct Switches {
  bool gravity = true;
  bool water = true;
  bool contact = true;
  bool fracture = true;
};

// Stresses at one end section of a beam, from its forces (docs/theory.md,
// "Failure and cohesive softening"): normal = worst-fibre normal stress,
// tension positive; shear = shear-force plus torsion shear stress [Pa].
struct SectionStress {
  double normal = 0.0;
  double shear = 0.0;
};
// A failure criterion: returns its index, the beam fails when >= 1.
// Swappable through Model::failure_criterion.
using FailureCriterion = double (*)(const SectionStress&, const BeamMaterial&);
// The default (docs/theory.md, "Failure and cohesive softening"): (tau/tau_s)^2 + sigma/sigma_t.
// Defined in src/physics/failure.cpp.
double mixed_mode_failure(const SectionStress& s, const BeamMaterial& mat);

// Per-beam coefficients derived by finalize() for the beam stage (flat,
// compact, read every step). Local axes: e1 along the beam a -> b,
// e2 in-plane normal, e3 out-of-plane normal (the columns of Beam::frame).
struct BeamCoefficients {
  Mat3 frame0 = Mat3::Identity();  // beam frame at t = 0 (world = body axes at t = 0)
  double rest_length = 0.0;        // centroid distance at t = 0 [m]
  double axial = 0.0;              // EA/L [N/m]
  double torsion = 0.0;            // GJ/L [N m]
  // Rotation-rotation blocks of the Timoshenko stiffness with the chord
  // frame (no transverse nodal displacement): M = k1 theta_near + k2 theta_far,
  // k1 = EI(4+Phi)/(L(1+Phi)), k2 = EI(2-Phi)/(L(1+Phi)), Phi = 12EI/(kappa G A L^2).
  double bend_out1 = 0.0, bend_out2 = 0.0;  // about e2 (I_out: bending out of the sheet plane)
  double bend_in1 = 0.0, bend_in2 = 0.0;    // about e3 (I_in: in-plane bending)
  double damping_time = 0.0;       // beta: damping forces = beta K d(deformation)/dt [s]
  // Section data for the failure check.
  double area = 0.0;               // A [m^2]
  double modulus_out = 0.0;        // W_out = I_out / (h/2) [m^3]
  double modulus_in = 0.0;         // W_in = I_in / (b/2) [m^3]
  double torsion_modulus = 0.0;    // W_t = J / min(b, h) [m^3]
  double fracture_energy = 0.0;    // G_f b h [J]
};

struct Beam {
  std::int32_t a = -1, b = -1;   // bodies, a < b
  BeamSection section;
  Mat3 frame = Mat3::Identity(); // initial beam frame (columns: axis a->b, in-plane normal, out-of-plane normal), world = body axes at t = 0
  // Derived by finalize(): effective moduli (calibrated or not) and damping.
  double youngs_modulus = 0.0, shear_modulus = 0.0;
  double damping_coefficient = 0.0;  // axial viscous coefficient c [N s/m]
};

enum class StructureType : std::uint8_t { inclined_plane = 0, wall = 1, cone = 2, ice_cover = 3 };

struct Structure {
  std::string name;
  StructureType type = StructureType::inclined_plane;
  std::vector<std::int32_t> bodies;  // fixed bodies that make it up
  double width = 0.0;                // for line loads F / width [m]
};

// A body that is a right prism in ConvexPolyhedron::prism's layout
// (bottom cap vertices 0..n-1, the top cap's n..2n-1 each one height along
// the axis above, side face 2+k from vertex k to k+1): what the water stage
// needs for its closed form (docs/theory.md, "Water"). sides = 0: not such
// a prism, the water stage clips the body.
struct PrismShape {
  int sides = 0;
  Vec3 axis = Vec3::UnitZ();          // unit, body frame: the top cap's normal
  double height = 0.0;                // [m]
  double base_area = 0.0;             // of a cap [m^2]
  Vec3 base_centroid = Vec3::Zero();  // of the bottom cap, body frame [m]
  Mat3 base_second_moment = Mat3::Zero();  // integral of (x - c)(x - c)^T over the bottom cap [m^4]
};

struct Model {
  // Bodies (structure of arrays; index = body id).
  std::vector<ConvexPolyhedron> shape;   // body frame, centroid at origin
  std::vector<double> mass;              // [kg]; 0 for fixed bodies
  std::vector<double> inv_mass;          // [1/kg]; 0 for driven and fixed
  std::vector<Mat3> inertia;             // body frame, about the centroid [kg m^2]
  std::vector<Mat3> inv_inertia;         // 0 for driven and fixed
  std::vector<double> volume;            // [m^3]
  std::vector<double> radius;            // bounding sphere about the centroid [m]
  std::vector<Vec3> initial_position;    // centroid at t = 0 [m]
  std::vector<BodyKind> kind;
  std::vector<BodyRole> role;
  std::vector<std::int32_t> structure_of;  // index into structures, or -1

  std::vector<Beam> beams;
  std::vector<Structure> structures;

  // Beam adjacency per body (CSR): beams of body i are
  // body_beams[body_beam_start[i] .. body_beam_start[i+1]).
  std::vector<std::int32_t> body_beam_start, body_beams;
  // The two bodies of every beam, a flat copy of Beam::a / Beam::b for the
  // per-step loops (a Beam is ~200 bytes; reading it only for its ends would
  // stream the whole array through the cache every step).
  std::vector<std::array<std::int32_t, 2>> beam_ends;

  // Derived by finalize() (docs/theory.md).
  std::vector<BeamCoefficients> beam_coef;   // per beam
  double beam_modulus_scale = 1.0;           // calibration factor applied to E and G (1 without calibration)
  // Faces of every body in its body frame (drag): faces of body i are
  // face_start[i] .. face_start[i+1] in face_area / face_centroid / face_normal.
  std::vector<std::int32_t> face_start;
  std::vector<double> face_area;
  std::vector<Vec3> face_centroid, face_normal;
  // The same shapes flat, in body order, for the water stage: vertices of
  // body i are vertex[vertex_start[i] .. vertex_start[i+1]) (body frame);
  // global face f's loop is face_loop[face_loop_start[f] .. face_loop_start[f+1])
  // (indices local to the body's vertices).
  std::vector<std::int32_t> vertex_start;
  std::vector<Vec3> vertex;
  std::vector<std::int32_t> face_loop_start, face_loop;
  std::vector<PrismShape> prism;             // per body
  int driven_count = 0;                      // number of driven bodies
  // The plan extent (x, y) of every body at t = 0 [m]: the tank, whose
  // cover reaches its walls. A dynamic body whose centroid is outside it
  // has left the tank (escaped_bodies).
  Vec2 tank_min = Vec2::Zero(), tank_max = Vec2::Zero();
  double initial_buoyancy_potential = 0.0;   // [J], so ledger potentials start at 0
  FailureCriterion failure_criterion = nullptr;  // nullptr: mixed_mode_failure

  double ice_density = 930.0;          // rho_i [kg/m^3]
  double ice_thickness = 0.045;        // h [m]
  double gravity = 9.81;               // g [m/s^2], acting in -z
  Vec3 drive_velocity = Vec3::Zero();  // velocity of driven bodies [m/s]
  double dt = 0.0;                     // time step [s]
  BeamMaterial beam_material;
  ContactParams contact;
  WaterParams water;
  Switches switches;

  int body_count() const { return static_cast<int>(mass.size()); }
  int beam_count() const { return static_cast<int>(beams.size()); }
};

// Model assembly. add_body takes a shape in world coordinates at t = 0,
// computes its exact mass properties and stores it re-centred.
int add_body(Model& m, const ConvexPolyhedron& world_shape, double density, BodyKind kind, BodyRole role);
// add_beam joins bodies a and b (any order; stored with a < b). A section
// length of 0 is replaced by the centroid distance. The beam frame: e1 along
// the chord, e2 = ez x e1 normalised (ex x e1 for a near-vertical chord),
// e3 = e1 x e2.
int add_beam(Model& m, int a, int b, const BeamSection& section);
// Derived data: adjacency, beam moduli (calibration), damping coefficients,
// contact parameters from the material. Call once after the last add_*.
void finalize(Model& m);

// Dynamic bodies whose centroid has left the tank (Model::tank_min /
// tank_max) in plan, above or below the cover: ice lost from the case.
int escaped_bodies(const Model& m, const State& s);

}  // namespace ice
