// icesim core speed: one time step of the paper's intact floating sheet
// (4.6 m x 17.5 m x 0.045 m, 1 422 and 36 709 elements from make_sheet_mesh),
// 1 and 2 OpenMP threads, with a per-stage breakdown. The model is built
// directly from the mesh (prisms at the floating draft, beams from the
// lattice); the sheet floats at rest, far end driven at 0.05 m/s.
// Record results in docs/performance.md, "Time step (icesim core)".
#include <benchmark/benchmark.h>
#include <omp.h>

#include <map>
#include <string>

#include "ice/mesh.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

namespace {

const ice::SheetMesh& paper_mesh(int n) {
  static std::map<int, ice::SheetMesh> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    ice::MeshOptions o;
    o.thickness = 0.045;
    o.elements = n;
    o.seed = 1;
    it = cache.emplace(n, ice::make_sheet_mesh(ice::rect_outline(4.6, 17.5), o)).first;
  }
  return it->second;
}

// fracture: failure checks on; contact: broad phase and narrow phase on.
ice::Model sheet_model(const ice::SheetMesh& mesh, bool water, bool fracture, bool contact) {
  ice::Model m;
  const double h = mesh.thickness, draft = m.ice_density / m.water.density * h;
  m.ice_thickness = h;
  m.switches.water = m.water.enabled = water;
  m.switches.fracture = fracture;
  m.switches.contact = contact;
  double x_max = 0.0;
  for (int i = 0; i < mesh.cell_count(); ++i) x_max = std::max(x_max, mesh.cell_centroid(i).x());
  for (int i = 0; i < mesh.cell_count(); ++i) {
    const bool driven = mesh.cell_centroid(i).x() > x_max - 0.1;
    ice::add_body(m, ice::ConvexPolyhedron::prism(mesh.cells[i], -draft, h - draft), m.ice_density,
                  driven ? ice::BodyKind::driven : ice::BodyKind::dynamic, ice::BodyRole::ice);
  }
  for (int k = 0; k < mesh.beam_count(); ++k)
    ice::add_beam(m, mesh.beam_cells[k][0], mesh.beam_cells[k][1], mesh.beam_section(k));
  m.drive_velocity = ice::Vec3(-0.05, 0.0, 0.0);
  ice::finalize(m);
  m.dt = ice::recommended_time_step(m);
  return m;
}

void run(benchmark::State& state, bool water, bool fracture, bool contact) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const ice::Model m = sheet_model(paper_mesh(n), water, fracture, contact);
  omp_set_num_threads(threads);
  ice::State s = ice::initial_state(m);
  ice::Workspace w;
  for (int k = 0; k < 20; ++k) ice::step(m, s, w);  // warm up, build the broad phase
  w.stage_seconds.fill(0.0);
  w.profile = true;
  for (auto _ : state) ice::step(m, s, w);
  const double steps = static_cast<double>(state.iterations());
  state.counters["elements"] = m.body_count();
  state.counters["beams"] = m.beam_count();
  state.counters["dt_s"] = m.dt;
  state.counters["elem_steps_per_s"] = benchmark::Counter(m.body_count() * steps, benchmark::Counter::kIsRate);
  state.counters["elem_steps_per_s_core"] =
      benchmark::Counter(m.body_count() * steps / threads, benchmark::Counter::kIsRate);
  for (int st = 0; st < ice::stage_count; ++st)
    if (w.stage_seconds[st] > 0.0) state.counters[std::string("ms_") + ice::stage_name(st)] = 1e3 * w.stage_seconds[st] / steps;
  omp_set_num_threads(omp_get_num_procs());
}

void BM_step_intact_floating_sheet(benchmark::State& state) { run(state, true, true, false); }
void BM_step_no_fracture(benchmark::State& state) { run(state, true, false, false); }
void BM_step_no_water(benchmark::State& state) { run(state, false, true, false); }
void BM_step_with_contact(benchmark::State& state) { run(state, true, true, true); }

void args(benchmark::internal::Benchmark* b) {
  for (int n : {1422, 36709})
    for (int t : {1, 2}) b->Args({n, t});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_step_intact_floating_sheet)->Apply(args);
BENCHMARK(BM_step_no_fracture)->Apply(args);
BENCHMARK(BM_step_no_water)->Apply(args);
BENCHMARK(BM_step_with_contact)->Apply(args);

}  // namespace

BENCHMARK_MAIN();
