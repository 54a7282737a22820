// Stacked contacts at the validation case's time step (docs/theory.md,
// "Contact damping at the step's time level"): hexagonal ice prisms
// (circumradius 0.1 m, h = 0.045 m) resting flat on one another on a fixed
// floor tilted 10 degrees, below the ice-ice friction angle atan 0.34 =
// 18.8 degrees, with the case's contact parameters (k_n = E/h, damping
// ratio 0.75, sigma_p = 40 kPa, mu = 0.34) and its dt = 1e-4 s, 2 s from
// touching. A stack of flat contacts is stiffer than one pair (its top
// eigenvalue approaches 4 k_n A / m, twice a pair's); with the contact
// dashpots at the lagged velocity it chattered and slid 2-15 cm from two
// blocks up. Wanted, for 1 to 6 blocks, flat or twisted:
// - quiet: RMS speed along the floor normal below 1e-5 m/s over the last
//   half second;
// - stuck: the top block moves less than 0.1 um in the last second;
// - the time step adds no slide: the top block's displacement along the
//   floor at dt = 1e-4 s is within 1 um of that at dt = 2.5e-5 s.
// (The displacement itself is the dt-independent response to gravity
// switched on at touching: 2.3, 4.9, 9.1, 16, 26 um for 2-6 blocks, the
// same at dt = 1.25e-5 s within 0.03 um; for 6 blocks 15 um of it is the
// elastic compliance of the tangential springs, sum_j j m g sin(10 deg) / k_t,
// the rest slip while the stack's lowest tangential mode overshoots in the
// first 20 ms.) Likewise a raft of three buoyant layers pressed up under a
// floating sheet.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "verification/contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

namespace {

constexpr double circumradius = 0.1, h = 0.045, case_dt = 1e-4;

// The validation case's material and contact parameters, nothing else on.
Model case_model() {
  Model m = bare_model();
  m.ice_density = 930.0;
  m.ice_thickness = h;
  m.beam_material.youngs_modulus = 70e6;
  m.beam_material.poisson_ratio = 0.3;
  m.contact.damping_ratio = 0.75;
  m.contact.plastic_limit = 40e3;
  m.contact.friction_ice_ice = 0.34;
  m.switches.gravity = true;
  m.gravity = 9.81;
  return m;
}

// A hexagonal prism turned by twist about z, from z0 to z0 + h, then by R.
ConvexPolyhedron hexagon(double twist, double z0, const Mat3& R, const Vec3& shift = Vec3::Zero()) {
  std::vector<Vec2> plan;
  for (int k = 0; k < 6; ++k) {
    const double t = twist + k * pi / 3.0;
    plan.emplace_back(circumradius * std::cos(t), circumradius * std::sin(t));
  }
  ConvexPolyhedron p = ConvexPolyhedron::prism(plan, z0, z0 + h);
  std::vector<Vec3> points;
  for (const Vec3& v : p.vertices) points.push_back(R * v + shift);
  return ConvexPolyhedron::from_points(points);
}

struct StackResult {
  double slide = 0.0;       // the top block's displacement along the floor after 2 s [m]
  double drift = 0.0;       // ... of it in the last second [m]
  double rms_normal = 0.0;  // RMS speed along the floor normal over the last 0.5 s [m/s]
  std::int64_t chattering = 0;  // most pairs the chatter watch flagged in one step
};

// n blocks on the floor tilted by tilt about y, each turned by twist more
// than the one below; 2 s from touching.
StackResult run_stack(int n, double twist, double dt, double tilt = 10.0 * pi / 180.0) {
  Model m = case_model();
  const Mat3 R = Eigen::AngleAxisd(tilt, Vec3::UnitY()).toRotationMatrix();
  // The floor: a 1 m x 1 m x 0.1 m slab whose top face, through the origin,
  // is tilted by R.
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) corners.push_back(R * Vec3(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.0 : -0.1));
  add_body(m, ConvexPolyhedron::from_points(corners), 1.0, BodyKind::fixed, BodyRole::ice_cover);
  std::vector<int> blocks;
  for (int i = 0; i < n; ++i)
    blocks.push_back(add_body(m, hexagon(i * twist, i * h, R), m.ice_density, BodyKind::dynamic, BodyRole::ice));
  finalize(m);
  m.dt = dt;
  State s = initial_state(m);
  Workspace w;
  const Vec3 normal = R * Vec3::UnitZ(), downslope = R * Vec3::UnitX();
  const int steps = static_cast<int>(std::lround(2.0 / dt)), quiet_from = steps - static_cast<int>(0.5 / dt);
  const int top = blocks.back();
  auto slide = [&] { return (s.position[top] - m.initial_position[top]).dot(downslope); };
  double sum2 = 0.0, slide_at_1s = 0.0;
  long samples = 0;
  for (int k = 0; k < steps; ++k) {
    step(m, s, w);
    if (k >= quiet_from)
      for (int b : blocks) sum2 += std::pow(s.velocity[b].dot(normal), 2), ++samples;
    if (k + 1 == steps / 2) slide_at_1s = slide();
  }
  StackResult r;
  r.slide = slide();
  r.drift = std::abs(r.slide - slide_at_1s);
  r.rms_normal = std::sqrt(sum2 / samples);
  r.chattering = w.contact.most_chattering_pairs;
  return r;
}

void check_stacks(double twist) {
  for (int n = 1; n <= 6; ++n) {
    const StackResult r = run_stack(n, twist, case_dt);
    const StackResult fine = run_stack(n, twist, case_dt / 4);
    INFO(n << " blocks, each turned " << twist << " rad on the one below: slide " << r.slide << " m (at dt/4 "
           << fine.slide << " m), drift in the last second " << r.drift << " m, RMS normal speed " << r.rms_normal
           << " m/s");
    CHECK(r.rms_normal < 1e-5);
    CHECK(r.drift < 0.1e-6);
    CHECK(std::abs(r.slide - fine.slide) < 1e-6);
    CHECK(r.chattering == 0);
  }
}

}  // namespace

TEST_CASE("Flat stacks of 1 to 6 blocks on a 10 degree floor stick and are quiet at dt = 1e-4 s",
          "[verification][contact][stack]") {
  check_stacks(0.0);
}

TEST_CASE("Twisted stacks of 1 to 6 blocks on a 10 degree floor stick and are quiet at dt = 1e-4 s",
          "[verification][contact][stack]") {
  check_stacks(0.3);
}

TEST_CASE("A raft of three buoyant layers under a floating sheet is quiet at dt = 1e-4 s",
          "[verification][contact][stack]") {
  Model m = case_model();
  m.switches.water = true;
  m.water.enabled = true;
  const double rho = m.ice_density, rho_w = m.water.density;
  // Sheet 1 m x 1 m x h; under it three layers of hexagons (three blocks
  // each, twisted from layer to layer), all touching at the start. The
  // sheet starts at the draft it has with the raft's net buoyancy pushing
  // it up; the blocks then only settle into their contact overlaps.
  const double S = 1.0, sheet_mass = rho * S * S * h;
  const double block_volume = 1.5 * std::sqrt(3.0) * circumradius * circumradius * h;
  const int layers = 3, per_layer = 3;
  const double lift = (rho_w - rho) * 9.81 * block_volume * layers * per_layer;  // raft's net buoyancy [N]
  const double sheet_draft = (sheet_mass * 9.81 - lift) / (rho_w * 9.81 * S * S);
  REQUIRE(sheet_draft > 0.0);
  const double sheet_bottom = -sheet_draft;
  add_body(m, ConvexPolyhedron::box(Vec3(-S / 2, -S / 2, sheet_bottom), Vec3(S / 2, S / 2, sheet_bottom + h)), rho,
           BodyKind::dynamic, BodyRole::ice);
  std::vector<int> blocks;
  for (int layer = 0; layer < layers; ++layer)
    for (int j = 0; j < per_layer; ++j) {
      const Vec3 shift((j - 1) * 2.0 * circumradius, 0.0, 0.0);
      blocks.push_back(add_body(m, hexagon(layer * 0.3, sheet_bottom - (layer + 1) * h, Mat3::Identity(), shift),
                                rho, BodyKind::dynamic, BodyRole::ice));
    }
  finalize(m);
  m.dt = case_dt;
  State s = initial_state(m);
  Workspace w;
  const int steps = static_cast<int>(std::lround(2.0 / m.dt)), quiet_from = steps - static_cast<int>(0.5 / m.dt);
  double sum2 = 0.0;
  long samples = 0;
  for (int k = 0; k < steps; ++k) {
    step(m, s, w);
    if (k >= quiet_from)
      for (int b : blocks) sum2 += std::pow(s.velocity[b].z(), 2), ++samples;
  }
  double slide = 0.0;
  for (int b : blocks) {
    const Vec3 d = s.position[b] - m.initial_position[b];
    slide = std::max(slide, std::hypot(d.x(), d.y()));
  }
  const double rms = std::sqrt(sum2 / samples);
  INFO("raft: largest horizontal drift " << slide << " m, RMS vertical speed " << rms << " m/s");
  CHECK(slide < 10e-6);
  CHECK(rms < 1e-5);
}

TEST_CASE("The chatter watch flags a stack stepped beyond its stable limit", "[verification][contact][stack]") {
  // Three flat blocks at dt = 2.5e-4 s, beyond their stable limit (2.2e-4 s
  // for a 1-D chain of three with the dashpots at the mid-step velocity,
  // docs/theory.md): they chatter and slide; at 1e-4 s nothing is flagged
  // (check_stacks above).
  const StackResult r = run_stack(3, 0.0, 2.5e-4);
  INFO("slide " << r.slide << " m, most pairs flagged in one step " << r.chattering);
  CHECK(r.slide > 1e-3);
  CHECK(r.chattering > 0);
}
