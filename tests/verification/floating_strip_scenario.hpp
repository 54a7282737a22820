// A floating strip of box elements with an edge line load V, against
// Hetenyi's semi-infinite beam on an elastic foundation (floating_beam_test.cpp,
// which states the closed form and the choices; the run time against error
// sweep, tests/bench/bench_runtime_error.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/lattice.hpp"

namespace ice::test {

namespace strip {
constexpr double h = 0.045, rho_i = 930.0, rho_w = 1000.0, g = 9.81;
}

struct Strip {
  Model m;
  State s;
  Workspace w;
  std::vector<int> ids;
  double dx = strip::h;  // element length along the strip [m]
};

// Elements dx long, width x h in section; time step dt_fraction x the
// stable limit.
inline Strip floating_strip(bool calibrate, bool fracture, double rho_ice = strip::rho_i, double width = strip::h,
                            double length = 3.6, double dx = strip::h,
                            double dt_fraction = time_step_safety_factor) {
  using namespace strip;
  Strip st;
  st.dx = dx;
  st.m = bare_model(true, true, fracture);
  st.m.beam_material.calibrate = calibrate;
  const int n = static_cast<int>(std::lround(length / dx));
  const double draft = rho_ice / rho_w * h;
  st.ids = add_chain(st.m, n, dx, width, h, rho_ice, 0.0, -draft);
  finalize(st.m);
  st.m.dt = dt_fraction * stable_time_step(st.m);
  st.s = initial_state(st.m);
  st.s.external_force.assign(st.m.body_count(), Vec3::Zero());
  st.s.external_torque.assign(st.m.body_count(), Vec3::Zero());
  return st;
}

// Line load V [N/m] (downwards) on the edge x = 0 of a strip of width b.
inline void load_edge(Strip& st, double V, double b = strip::h) {
  const int edge = st.ids.front();
  st.s.external_force[edge] = Vec3(0.0, 0.0, -V * b);
  // Moment of the force at the edge about the centroid: (-dx/2, 0, 0) x (0, 0, -V b).
  st.s.external_torque[edge] = Vec3(-0.5 * st.dx, 0.0, 0.0).cross(Vec3(0.0, 0.0, -V * b));
}

inline double beta_beam(double E) {
  using namespace strip;
  return std::pow(3.0 * rho_w * g / (E * h * h * h), 0.25);
}

// Ramp the edge line load V smoothly over T, then hold for T/2; returns the
// largest relative profile error over the first 1.2 m against w(x; beta).
struct Profile {
  double edge_sim, edge_ref, max_error;
  long steps;
};
inline Profile loaded_profile(Strip& st, double V, double beta) {
  using namespace strip;
  const double T = 3.0;  // about 7 heave periods
  const int edge = st.ids.front();
  long steps = 0;
  while (st.s.time < 1.5 * T) {
    load_edge(st, V * smooth_ramp(st.s.time, T));
    step(st.m, st.s, st.w);
    ++steps;
  }
  const double w0 = 2.0 * V * beta / (rho_w * g);
  Profile p{0.0, w0, 0.0, steps};
  for (int i : st.ids) {
    const double x = st.m.initial_position[i].x();  // from the edge
    if (x > 1.2) break;
    const double w_sim = st.m.initial_position[i].z() - st.s.position[i].z();
    const double w_ref = w0 * std::exp(-beta * x) * std::cos(beta * x);
    if (i == edge) p.edge_sim = w_sim;
    p.max_error = std::max(p.max_error, std::abs(w_sim - w_ref) / w0);
  }
  return p;
}

}  // namespace ice::test
