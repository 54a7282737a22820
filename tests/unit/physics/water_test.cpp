// The water stage's closed form for right prisms (Model::prism) against the
// general waterline clipping of the same body.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/step.hpp"

using namespace ice;

namespace {

// The same prism with its faces listed from the second one on: no longer in
// ConvexPolyhedron::prism's layout, so the water stage clips it.
ConvexPolyhedron reordered(const ConvexPolyhedron& p) {
  ConvexPolyhedron q = p;
  std::rotate(q.faces.begin(), q.faces.begin() + 1, q.faces.end());
  std::rotate(q.planes.begin(), q.planes.begin() + 1, q.planes.end());
  return q;
}

// A convex polygon: n points on an ellipse at sorted random angles.
std::vector<Vec2> random_plan(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rx = 0.05 + 0.2 * u(rng), ry = 0.05 + 0.2 * u(rng);
  std::vector<double> angle(n);
  for (int k = 0; k < n; ++k) angle[k] = (k + 0.2 + 0.6 * u(rng)) * 2.0 * pi / n;
  std::vector<Vec2> plan;
  for (double a : angle) plan.emplace_back(rx * std::cos(a), ry * std::sin(a));
  return plan;
}

}  // namespace

TEST_CASE("Water on a tilted, moving prism: the closed form equals the clipped body", "[physics][water]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int closed_form = 0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    const int sides = 3 + trial % 6;
    const double h = 0.03 + 0.3 * (0.5 + 0.5 * u(rng));
    const ConvexPolyhedron prism = ConvexPolyhedron::prism(random_plan(rng, sides), 0.0, h);
    Model m;
    m.switches.contact = false;
    m.switches.fracture = false;
    m.water.drag_coefficient = 1.0;
    add_body(m, prism, m.ice_density, BodyKind::dynamic, BodyRole::ice);
    add_body(m, reordered(prism), m.ice_density, BodyKind::dynamic, BodyRole::ice);
    finalize(m);
    REQUIRE(m.prism[0].sides == sides);
    REQUIRE(m.prism[1].sides == 0);
    m.dt = 1e-5;

    // A random pose with tilts up to about 30 degrees, the centroid within
    // a body height of the water line, and a random motion (for the drag).
    State s = initial_state(m);
    const Quat q = (Eigen::AngleAxisd(pi * u(rng), Vec3::UnitZ()) * Eigen::AngleAxisd(0.5 * u(rng), Vec3::UnitX()) *
                    Eigen::AngleAxisd(0.3 * u(rng), Vec3::UnitY()))
                       .normalized();
    const Vec3 x(0.3, -0.2, m.water.surface_z + 0.6 * h * u(rng));
    const Vec3 v(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)), w(2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng));
    for (int i = 0; i < 2; ++i) {
      s.position[i] = x;
      s.orientation[i] = q;
      s.velocity[i] = v;
      s.angular_velocity[i] = w;
    }
    // The closed form applies when every side edge crosses the water.
    const Mat3 R = q.toRotationMatrix();
    bool crossing = true;
    for (int k = 0; k < sides; ++k) {
      const double zb = (R * m.shape[0].vertices[k] + x).z(), zt = (R * m.shape[0].vertices[sides + k] + x).z();
      crossing = crossing && zb < m.water.surface_z && zt > m.water.surface_z;
    }
    closed_form += crossing;

    Workspace ws;
    step(m, s, ws);
    const double weight = m.mass[0] * m.gravity;  // force scale
    const double arm = m.radius[0];
    INFO("trial " << trial << ", sides " << sides << (crossing ? ", closed form" : ", both clipped"));
    CHECK((ws.water_force[0] - ws.water_force[1]).norm() <= 1e-12 * weight);
    CHECK((ws.water_torque[0] - ws.water_torque[1]).norm() <= 1e-12 * weight * arm);
    CHECK((ws.drag_force[0] - ws.drag_force[1]).norm() <= 1e-12 * weight);
    CHECK((ws.drag_torque[0] - ws.drag_torque[1]).norm() <= 1e-12 * weight * arm);
    CHECK(std::abs(ws.buoyancy_potential[0] - ws.buoyancy_potential[1]) <= 1e-12 * weight * arm);
  }
  // Both kinds of pose were met.
  CHECK(closed_form >= trials / 4);
  CHECK(closed_form <= trials - trials / 4);
}
