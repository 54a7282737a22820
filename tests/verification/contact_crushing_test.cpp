// Local crushing (docs/theory.md, "Contact"): a cube with one edge down, driven
// at constant speed into a fixed plate. The overlap is a triangular prism
// of depth d, contact area |S| = 2 L d; once the elastic force k_n V would
// exceed sigma_p |S| (at d = 2 sigma_p / k_n = 51 um) the normal force is
// sigma_p x 2 L d (2 %), and the crushing work sigma_p V_p goes to the
// ledger's plastic term.
#include <catch2/catch.hpp>

#include "contact_support.hpp"

using namespace ice;
using namespace ice::contact_test;

TEST_CASE("contact: crushing force is sigma_p times the contact area") {
  Model m = bare_model();
  const double a = 0.1, L = a, speed = 0.01, gap = 1e-4;
  const int plate = add_structure(m, ConvexPolyhedron::box(Vec3(-1, -1, -0.5), Vec3(1, 1, 0)), "plate", StructureType::wall);
  const Mat3 R = Eigen::AngleAxisd(pi / 4, Vec3::UnitY()).toRotationMatrix();
  const double half_diagonal = a / std::sqrt(2.0);
  const ConvexPolyhedron cube = ConvexPolyhedron::box(Vec3::Constant(-a / 2), Vec3::Constant(a / 2));
  const int block = add_body(m, cube.transformed(R, Vec3(0, 0, half_diagonal + gap)), m.ice_density,
                             BodyKind::driven, BodyRole::ice);
  m.drive_velocity = Vec3(0, 0, -speed);
  finalize(m);
  m.dt = 1e-4;
  State s = initial_state(m);
  Workspace w;
  const ContactCoefficients c = contact_coefficients(m);
  const double d_yield = 2.0 * c.plastic_limit / c.normal_stiffness;
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    step(m, s, w);
    // Depth at the time the forces were computed (before this step's move).
    const double z_edge = s.position[block].z() + speed * m.dt - half_diagonal;
    const double d = -z_edge;
    if (d < 4.0 * d_yield) continue;
    const double expected = c.plastic_limit * 2.0 * L * d;
    const Vec3 load = s.structure_force[0];
    worst = std::max(worst, std::abs(-load.z() - expected) / expected);
    CHECK(std::abs(load.x()) < 1e-9 * expected);
    CHECK(std::abs(load.y()) < 1e-9 * expected);
    ++checked;
  }
  INFO("worst relative error " << worst << " over " << checked << " steps");
  CHECK(checked > 500);
  CHECK(worst < 0.02);
  // Work of the drive = integral of sigma_p 2 L d dd = sigma_p L d^2 (2 %);
  // the ledger books it as crushing plus the small stored elastic part (1 %).
  const double d_end = -(s.position[block].z() - half_diagonal);
  const double work = c.plastic_limit * L * d_end * d_end;
  INFO("driven work " << s.energy.driven_work << " analytic " << work << " plastic " << s.energy.contact_plastic
                      << " elastic " << s.energy.contact_elastic);
  CHECK(s.energy.driven_work == Approx(work).epsilon(0.02));
  CHECK(s.energy.contact_plastic + s.energy.contact_elastic == Approx(s.energy.driven_work).epsilon(0.01));
  (void)plate;
}
