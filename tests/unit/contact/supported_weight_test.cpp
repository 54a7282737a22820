// supported_weight: the net weight of the ice bodies touching each structure,
// each body counted once however many of the structure's bodies it touches,
// with the buoyancy of its submerged part taken off (closed-form box volumes);
// ride_up_height: the highest vertex above the water of the ice touching it.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/contact.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

using namespace ice;

namespace {

constexpr double L = 0.2, h = 0.045;

Model dry_model() {
  Model m;
  m.switches.water = m.water.enabled = m.switches.fracture = false;
  return m;
}

int add_fixed(Model& m, const Vec3& lo, const Vec3& hi) {
  return add_body(m, ConvexPolyhedron::box(lo, hi), 1.0, BodyKind::fixed, BodyRole::structure);
}

void add_structure(Model& m, const std::string& name, std::vector<int> bodies) {
  for (int b : bodies) m.structure_of[b] = static_cast<int>(m.structures.size());
  m.structures.push_back(Structure{name, StructureType::wall, std::move(bodies), 1.0});
}

}  // namespace

TEST_CASE("supported_weight counts a block resting on two plates of one structure once", "[physics][contact]") {
  Model m = dry_model();
  // Two plates with tops at z = 0, side by side under the block.
  const int p1 = add_fixed(m, Vec3(-0.5, -0.5, -0.1), Vec3(0.0, 0.5, 0.0));
  const int p2 = add_fixed(m, Vec3(0.0, -0.5, -0.1), Vec3(0.5, 0.5, 0.0));
  const int far = add_fixed(m, Vec3(5.0, 5.0, -0.1), Vec3(6.0, 6.0, 0.0));
  const double sink = 2e-6;  // a small initial overlap with the plates
  const int block = add_body(m, ConvexPolyhedron::box(Vec3(-L / 2, -L / 2, -sink), Vec3(L / 2, L / 2, h - sink)), 930.0,
                             BodyKind::dynamic, BodyRole::ice);
  add_structure(m, "plates", {p1, p2});
  add_structure(m, "far", {far});
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  State s = initial_state(m);
  Workspace w;
  step(m, s, w);
  const std::vector<double> W = supported_weight(m, s);
  REQUIRE(W.size() == 2);
  CHECK(W[0] == Approx(m.mass[block] * m.gravity).epsilon(1e-12));
  CHECK(W[1] == 0.0);
}

TEST_CASE("supported_weight takes off the buoyancy of the submerged part", "[physics][contact]") {
  Model m;
  m.switches.fracture = false;
  // A wall just touching the block's +x face; the block 0.8 h deep (its
  // floating draft is 0.93 h, so it is not yet afloat).
  const int wall = add_fixed(m, Vec3(L / 2 - 1e-5, -0.5, -0.5), Vec3(L / 2 + 0.1, 0.5, 0.5));
  const double depth = 0.8 * h;
  const int block = add_body(m, ConvexPolyhedron::box(Vec3(-L / 2, -L / 2, -depth), Vec3(L / 2, L / 2, h - depth)), 930.0,
                             BodyKind::dynamic, BodyRole::ice);
  add_structure(m, "wall", {wall});
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  State s = initial_state(m);
  Workspace w;
  step(m, s, w);
  // The block has moved by O(g dt^2) in the step: its depth now.
  const double depth_now = 0.5 * h - s.position[block].z();
  const double expected = m.gravity * (m.mass[block] - m.water.density * L * L * depth_now);
  const std::vector<double> W = supported_weight(m, s);
  REQUIRE(W.size() == 1);
  CHECK(expected > 0.1 * m.mass[block] * m.gravity);
  CHECK(W[0] == Approx(expected).epsilon(1e-6));
  // Lifted clear of the wall, it supports nothing.
  s.contacts.clear();
  CHECK(supported_weight(m, s)[0] == 0.0);
}

TEST_CASE("ride_up_height is the highest vertex above the water of the ice touching the structure", "[physics][contact]") {
  Model m = dry_model();
  // A block resting on a plate whose top is 0.3 m above the water surface,
  // tilted about y so that its highest vertex is at a closed-form height.
  m.water.surface_z = -0.05;
  const int plate = add_fixed(m, Vec3(-0.5, -0.5, 0.2), Vec3(0.5, 0.5, 0.3));
  const int far = add_fixed(m, Vec3(5.0, 5.0, -0.1), Vec3(6.0, 6.0, 0.0));
  const double sink = 2e-6;
  const int block = add_body(m, ConvexPolyhedron::box(Vec3(-L / 2, -L / 2, 0.3 - sink), Vec3(L / 2, L / 2, 0.3 + h - sink)),
                             930.0, BodyKind::dynamic, BodyRole::ice);
  add_structure(m, "plate", {plate});
  add_structure(m, "far", {far});
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  State s = initial_state(m);
  Workspace w;
  step(m, s, w);
  std::vector<double> H = ride_up_height(m, s);
  REQUIRE(H.size() == 2);
  // The block's top face, after one step's fall of g dt^2 at most.
  const double top = 0.3 + h - sink - m.water.surface_z;
  CHECK(H[0] == Approx(top).margin(m.gravity * m.dt * m.dt));
  CHECK(H[1] == 0.0);
  // Tilted by a about its centroid: the top corner rises by (L/2) sin a + (h/2) (cos a - 1).
  const double a = 0.1;
  s.orientation[block] = Quat(Eigen::AngleAxisd(a, Vec3::UnitY()));
  const Vec3 c = s.position[block];
  const double expected = c.z() + 0.5 * L * std::sin(a) + 0.5 * h * std::cos(a) - m.water.surface_z;
  H = ride_up_height(m, s);  // the touching pairs of the last contact stage
  CHECK(H[0] == Approx(expected).epsilon(1e-12));
  s.contacts.clear();
  CHECK(ride_up_height(m, s)[0] == 0.0);
}
