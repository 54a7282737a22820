// A free floating slab released from rest off its draft (floating_test.cpp;
// the run time against error sweep, tests/bench/bench_runtime_error.cpp):
// draft rho_i/rho_w h and heave at omega = sqrt(rho_w g/(rho_i h))
// (docs/theory.md, "Reference values for verification").
#pragma once
#include <vector>

#include "ice/step.hpp"
#include "verification/lattice.hpp"

namespace ice::test {

namespace slab {
constexpr double h = 0.045, rho_i = 930.0;
}

struct Slab {
  Model m;
  State s;
  Workspace w;
};

// A side x side slab (0.5 m) released from rest with its bottom at depth
// draft + offset, stepped with dt [s].
inline Slab released_slab(double offset, double drag_coefficient, double dt = 2e-4, double side = 0.5) {
  using namespace slab;
  Slab sl;
  sl.m = bare_model(true, true, false);
  sl.m.water.drag_coefficient = drag_coefficient;
  const double draft = rho_i / sl.m.water.density * h;
  add_body(sl.m, ConvexPolyhedron::box(Vec3(0, 0, -draft - offset), Vec3(side, side, h - draft - offset)), rho_i,
           BodyKind::dynamic, BodyRole::ice);
  finalize(sl.m);
  sl.m.dt = dt;
  sl.s = initial_state(sl.m);
  return sl;
}

inline double draft_of(const Slab& sl) { return -(sl.s.position[0].z() - 0.5 * slab::h); }

// Heave until t_end [s]: the upward crossings of the draft through the
// equilibrium draft [m] (interpolated in time) and the angular frequency
// from their mean period (0 with fewer than two crossings).
struct Heave {
  std::vector<double> crossings;
  double omega = 0.0;  // [rad/s]
  long steps = 0;
};
inline Heave heave(Slab& sl, double draft, double t_end) {
  Heave r;
  double prev = draft_of(sl) - draft, prev_t = 0.0;
  while (sl.s.time < t_end) {
    step(sl.m, sl.s, sl.w);
    ++r.steps;
    const double x = draft_of(sl) - draft;
    if (prev < 0.0 && x >= 0.0) r.crossings.push_back(prev_t + (sl.s.time - prev_t) * (-prev) / (x - prev));
    prev = x, prev_t = sl.s.time;
  }
  if (r.crossings.size() >= 2) {
    const double period = (r.crossings.back() - r.crossings.front()) / (r.crossings.size() - 1);
    r.omega = 2.0 * pi / period;
  }
  return r;
}

}  // namespace ice::test
