// How conservative is the stable time step estimate? For the paper's
// floating sheet (make_sheet_mesh, seed 1; water on, no fracture, no
// contact) this finds the empirical stability limit by bisection: each trial
// runs a few thousand steps at dt = f x stable_time_step(m) from a small
// random velocity field and counts as unstable if the state blows up
// (NumericalError or a speed 100x the initial one). Prints f at the limit
// (1 would be an exact estimate; above 1 it is conservative).
// Usage: bench_time_step [ELEMENTS=1422] [STEPS=4000]
// (the --benchmark_* options that `make bench` passes are ignored).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "ice/mesh.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

namespace {

ice::Model sheet_model(int elements) {
  ice::MeshOptions o;
  o.thickness = 0.045;
  o.elements = elements;
  o.seed = 1;
  const ice::SheetMesh mesh = ice::make_sheet_mesh(ice::rect_outline(4.6, 17.5), o);
  ice::Model m;
  const double h = mesh.thickness, draft = m.ice_density / m.water.density * h;
  m.ice_thickness = h;
  m.switches.fracture = m.switches.contact = false;
  for (int i = 0; i < mesh.cell_count(); ++i)
    ice::add_body(m, ice::ConvexPolyhedron::prism(mesh.cells[i], -draft, h - draft), m.ice_density,
                  ice::BodyKind::dynamic, ice::BodyRole::ice);
  for (int k = 0; k < mesh.beam_count(); ++k)
    ice::add_beam(m, mesh.beam_cells[k][0], mesh.beam_cells[k][1], mesh.beam_section(k));
  ice::finalize(m);
  return m;
}

bool stable(ice::Model m, double dt, int steps) {
  m.dt = dt;
  ice::State s = ice::initial_state(m);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < m.body_count(); ++i) {
    s.velocity[i] = 1e-3 * ice::Vec3(u(rng), u(rng), u(rng));
    s.angular_velocity[i] = 0.1 * ice::Vec3(u(rng), u(rng), u(rng));
  }
  ice::Workspace w;
  try {
    for (int k = 0; k < steps; ++k) {
      ice::step(m, s, w);
      if (k % 100 == 0)
        for (int i = 0; i < m.body_count(); ++i)
          if (s.velocity[i].norm() > 0.17) return false;  // 100 x the initial speed
    }
  } catch (const ice::NumericalError&) {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int args[2] = {1422, 4000}, k = 0;
  for (int i = 1; i < argc && k < 2; ++i)
    if (std::string(argv[i]).rfind("--", 0) != 0) args[k++] = std::atoi(argv[i]);
  const ice::Model m = sheet_model(args[0]);
  const double estimate = ice::stable_time_step(m);
  const ice::LatticeSpectrum sp = ice::lattice_spectrum(m);
  std::printf("lattice spectrum: omega %.6g rad/s, damping %.6g 1/s after %d iterations; undamped 2/omega %.4g s\n",
              sp.omega, sp.damping, sp.iterations, 2.0 / sp.omega);
  double lo = 0.5, hi = 8.0;  // factors of the estimate
  if (!stable(m, lo * estimate, args[1])) lo = 0.0;
  for (int it = 0; it < 8; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(m, mid * estimate, args[1]) ? lo : hi) = mid;
    std::printf("  f = %.3f %s\n", mid, lo == mid ? "stable" : "unstable");
  }
  std::printf("elements %d beams %d: estimate %.4g s, empirical limit %.3f-%.3f x estimate (%d steps per trial)\n",
              m.body_count(), m.beam_count(), estimate, lo, hi, args[1]);
  return 0;
}
