// Small test models built directly with add_body / add_beam / finalize:
// chains and strips of box elements (verification tests only).
#pragma once
#include <vector>

#include "ice/mesh.hpp"
#include "ice/model.hpp"

namespace ice::test {

// A straight chain of n boxes along x, each dx long, width b (y) and height h
// (z), the first box starting at x = x0, bottom at z_bottom; beams join
// neighbours with the shared face's rectangular section. Returns body ids.
inline std::vector<int> add_chain(Model& m, int n, double dx, double b, double h, double density, double x0 = 0.0,
                                  double z_bottom = 0.0, BodyKind first = BodyKind::dynamic) {
  std::vector<int> ids;
  for (int i = 0; i < n; ++i) {
    const Vec3 lo(x0 + i * dx, -0.5 * b, z_bottom), hi(x0 + (i + 1) * dx, 0.5 * b, z_bottom + h);
    ids.push_back(add_body(m, ConvexPolyhedron::box(lo, hi), density, i == 0 ? first : BodyKind::dynamic, BodyRole::ice));
  }
  for (int i = 0; i + 1 < n; ++i) add_beam(m, ids[i], ids[i + 1], rectangular_section(b, h, dx));
  return ids;
}

// A rectangular grid of nx x ny square boxes (side dx, height h) from
// (0, 0) with beams between edge neighbours; id of cell (i, j) is
// first + j * nx + i. Cells with i >= nx - driven_columns are driven.
inline std::vector<int> add_grid(Model& m, int nx, int ny, double dx, double h, double density, double z_bottom,
                                 int driven_columns = 0) {
  std::vector<int> ids;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec3 lo(i * dx, j * dx, z_bottom), hi((i + 1) * dx, (j + 1) * dx, z_bottom + h);
      const BodyKind kind = i >= nx - driven_columns ? BodyKind::driven : BodyKind::dynamic;
      ids.push_back(add_body(m, ConvexPolyhedron::box(lo, hi), density, kind, BodyRole::ice));
    }
  const BeamSection s = rectangular_section(dx, h, dx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) add_beam(m, ids[j * nx + i], ids[j * nx + i + 1], s);
      if (j + 1 < ny) add_beam(m, ids[j * nx + i], ids[(j + 1) * nx + i], s);
    }
  return ids;
}

// A model with only the stages a test asks for.
inline Model bare_model(bool gravity, bool water, bool fracture) {
  Model m;
  m.switches.gravity = gravity;
  m.switches.water = water;
  m.water.enabled = water;
  m.switches.fracture = fracture;
  m.switches.contact = false;
  return m;
}

// Smooth ramp from 0 to 1 over [0, T] with zero first and second
// derivatives at both ends (quasi-static loading without ringing).
inline double smooth_ramp(double t, double T) {
  if (t >= T) return 1.0;
  if (t <= 0.0) return 0.0;
  const double x = t / T;
  return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
}

}  // namespace ice::test
