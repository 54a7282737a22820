// Blocks dropped onto each other must come to rest stacked: four
// hexagonal prisms (0.045 m thick, tilted +-0.15 rad) dropped 0.04-0.3 m
// onto a floor. Before the crushing cut was re-made when the bodies overlap
// in more than it ever crushed (contact.cpp, crush), the upper ones crushed
// their way through the lowest and all three ended on the floor: the cut
// drifted out of parallel with the face it pressed on, the elastic overlap
// became a sliver, and the capped force sigma_p A collapsed
// (docs/theory.md, "Crushing").
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

TEST_CASE("contact: dropped blocks come to rest stacked, not through each other", "[verification][contact]") {
  Model m = bare_model();
  m.switches.gravity = true;
  add_structure(m, ConvexPolyhedron::box(Vec3(-2, -2, -0.2), Vec3(2, 2, 0)), "floor", StructureType::wall);
  const double h = 0.045;
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.push_back(0.1 * Vec2(std::cos(k * pi / 3), std::sin(k * pi / 3)));
  const int blocks = 4;
  for (int k = 0; k < blocks; ++k) {
    const Mat3 R = Eigen::AngleAxisd(k % 2 ? -0.15 : 0.15, Vec3(1, 0.3 * k, 0).normalized()).toRotationMatrix();
    add_body(m, ConvexPolyhedron::prism(hex, -h / 2, h / 2).transformed(R, Vec3(0.01 * k, 0, 0.06 + 0.09 * k)),
             m.ice_density, BodyKind::dynamic, BodyRole::ice);
  }
  finalize(m);
  m.dt = recommended_time_step(m);
  State s = initial_state(m);
  Workspace w;
  for (int k = 0; k < 20000; ++k) step(m, s, w);  // about 1.9 s
  std::vector<double> z;
  for (int i = 1; i <= blocks; ++i) z.push_back(s.position[i].z());
  std::sort(z.begin(), z.end());
  INFO("resting heights " << z[0] << " " << z[1] << " " << z[2] << " " << z[3] << " m");
  CHECK(z[0] > 0.4 * h);  // the lowest block still above the floor's surface
  for (int k = 1; k < blocks; ++k) CHECK(z[k] - z[k - 1] > 0.5 * h);  // no block sunk into another by over h / 2
}
