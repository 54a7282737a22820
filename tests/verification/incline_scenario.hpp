// A block on an inclined plane (contact_incline_test.cpp; the run time
// against error sweep, tests/bench/bench_runtime_error.cpp): mu = 0.34
// (friction angle 18.78 deg) between ice and the ice-cover plane; above the
// friction angle it slides at g (sin theta - mu cos theta).
#pragma once
#include <cmath>

#include "ice/structures.hpp"
#include "verification/contact_support.hpp"

namespace ice::contact_test {

struct Slope {
  Model m;
  int block = -1, plane = -1;
  Vec3 downhill = Vec3::Zero();
};

// Block (L along the slope, L across, 0.045 m thick) lying on the slope at
// its normal equilibrium overlap; time step dt_fraction x the stable limit;
// skin: the broad phase's Verlet skin [m] (0: derived).
inline Slope slope(double angle_deg, BodyRole plane_role, double dt_fraction = 0.5, double L = 0.2,
                   double skin = 0.0) {
  Slope r;
  Model& m = r.m;
  m = bare_model();
  m.switches.gravity = true;
  m.contact.skin = skin;
  const double th = angle_deg * pi / 180.0;
  InclinedPlane ip;
  ip.angle = th;
  ip.width = 1.0;
  ip.bottom_z = -1.0;
  ip.top_z = 1.0;
  ip.thickness = 0.3;
  r.plane = add_structure(m, inclined_plane_shape(ip), "plane", StructureType::inclined_plane, plane_role);
  const Vec3 n(std::sin(th), 0, std::cos(th));
  r.downhill = Vec3(std::cos(th), 0, -std::sin(th));
  const double h = 0.045;
  const double kn = contact_coefficients(m).normal_stiffness;
  const double pressure = m.ice_density * h * m.gravity * std::cos(th);
  const double overlap = pressure / kn;
  const Mat3 R = Eigen::AngleAxisd(th, Vec3::UnitY()).toRotationMatrix();  // z -> n
  const Vec3 centre = Vec3(0, 0, 0) + (0.5 * h - overlap) * n;                // above the waterline point
  const ConvexPolyhedron box = ConvexPolyhedron::box(Vec3(-L / 2, -L / 2, -h / 2), Vec3(L / 2, L / 2, h / 2));
  r.block = add_body(m, box.transformed(R, centre), m.ice_density, BodyKind::dynamic, BodyRole::ice);
  finalize(m);
  m.dt = dt_fraction * stable_time_step(m);
  return r;
}

// The block's downhill acceleration between t = 0.2 s and 1 s [m/s^2].
struct Sliding {
  double acceleration, expected;
  long steps;
};
inline Sliding sliding(Slope& sl, double angle_deg) {
  Model& m = sl.m;
  State s = initial_state(m);
  Workspace w;
  const double th = angle_deg * pi / 180.0;
  const double expected = m.gravity * (std::sin(th) - 0.34 * std::cos(th));
  const int n1 = static_cast<int>(0.2 / m.dt), n2 = static_cast<int>(1.0 / m.dt);
  double v1 = 0, t1 = 0;
  for (int i = 0; i < n2; ++i) {
    step(m, s, w);
    if (i + 1 == n1) v1 = s.velocity[sl.block].dot(sl.downhill), t1 = s.time;
  }
  const double a = (s.velocity[sl.block].dot(sl.downhill) - v1) / (s.time - t1);
  return {a, expected, n2};
}

}  // namespace ice::contact_test
