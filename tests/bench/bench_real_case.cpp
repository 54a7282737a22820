// The validation case itself as a benchmark scene: a checkpoint of a
// Saarinen run (at L = 2, 7.35 or 11.29 m: tests/bench/real_case.sh makes them)
// stepped on for a while, timed per stage, with the contact counts per step.
//
//   bench_real_case CHECKPOINT [STEPS] [THREADS] [DT] [REFRESH]
//                                      (defaults 5000, 1, the run's dt, the run's refresh)
//
// REFRESH sets contact.overlap_refresh_steps (DT 0: the run's dt); the
// scene starts with no kept overlaps, so its first exact step sets them.
// DT [s] steps the scene at another time step than its run's (a stability
// probe: the velocities are taken as they are, half a step of the old dt
// behind); the counts say whether contact pairs chattered (the watch of
// docs/theory.md, "Time step") and how much the energy ledger's residual
// moved over the steps.
// Prints one JSON object: the scene (t, L, bodies, intact beams), steps/s,
// ms/step, the share of each stage in the wall time, and per step the
// candidates, sphere and plane rejects, clipped and touching pairs. The
// first 200 steps warm the caches and are not counted. The state after the
// steps is the same for any THREADS (the benchmark prints its checksum).
// Record results in docs/performance.md, "The real case".
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

#include "checkpoint_scene.hpp"
#include "ice/stage.hpp"
#include "ice/step.hpp"
#include "ice/workspace.hpp"

using namespace ice;

namespace {

// Bitwise checksum of positions and velocities (FNV-1a over the bytes).
std::uint64_t checksum(const State& s) {
  std::uint64_t h = bench::fnv1a_start;
  for (const Vec3& x : s.position) h = bench::fnv1a(h, x.data(), 3 * sizeof(double));
  for (const Vec3& v : s.velocity) h = bench::fnv1a(h, v.data(), 3 * sizeof(double));
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 6) {
    std::cerr << "usage: bench_real_case CHECKPOINT [STEPS] [THREADS] [DT] [REFRESH]\n";
    return 2;
  }
  const std::string path = argv[1];
  const long steps = argc > 2 ? std::stol(argv[2]) : 5000;
  const int threads = argc > 3 ? std::stoi(argv[3]) : 1;
  try {
    omp_set_num_threads(threads);
    auto [m, s] = bench::load_checkpoint_scene(path);
    if (argc > 4) {
      const double dt = std::stod(argv[4]);
      if (!(dt >= 0.0)) throw std::invalid_argument("DT must be positive (0: the run's)");
      if (dt > 0.0) m.dt = dt;
    }
    if (argc > 5) {
      m.contact.overlap_refresh_steps = std::stoi(argv[5]);
      if (m.contact.overlap_refresh_steps < 1) throw std::invalid_argument("REFRESH must be at least 1");
    }
    const double t0 = s.time, L0 = s.pushed_length;
    std::int64_t intact = 0;
    for (auto b : s.bond) intact += b != BondState::broken;
    Workspace w;
    w.resize(m);
    for (int k = 0; k < 200; ++k) step(m, s, w);
    w.profile = true;
    w.stage_seconds.fill(0.0);
    const ContactWorkspace before = w.contact;
    w.contact.most_chattering_pairs = 0;
    const double residual_before = s.energy.residual;
    std::int64_t candidates = 0;
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) {
      step(m, s, w);
      candidates += static_cast<std::int64_t>(w.contact.candidates.size());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double n = static_cast<double>(steps);
    double total = 0;
    for (double t : w.stage_seconds) total += t;
    std::printf("{\"checkpoint\": \"%s\", \"t_s\": %.4f, \"L_m\": %.4f, \"bodies\": %d, \"beams\": %d, \"unbroken_beams\": %lld,\n",
                path.c_str(), t0, L0, m.body_count(), m.beam_count(), static_cast<long long>(intact));
    std::printf(" \"overlap_refresh_steps\": %d,", m.contact.overlap_refresh_steps);
    std::printf(" \"threads\": %d, \"dt_s\": %.6g, \"steps\": %ld, \"steps_per_s\": %.1f, \"ms_per_step\": %.4f,\n", threads,
                m.dt, steps, n / wall, 1e3 * wall / n);
    std::printf(" \"most_chattering_pairs\": %lld, \"energy_residual_change_J\": %.6g,\n",
                static_cast<long long>(w.contact.most_chattering_pairs), s.energy.residual - residual_before);
    std::printf(" \"per_step\": {\"candidates\": %.1f, \"sphere_rejects\": %.1f, \"plane_rejects\": %.1f, \"clipped\": %.1f, "
                "\"touching\": %.1f, \"predicted\": %.1f, \"rebuilds\": %.4f},\n",
                candidates / n, (w.contact.sphere_rejects - before.sphere_rejects) / n,
                (w.contact.plane_rejects - before.plane_rejects) / n, (w.contact.clipped - before.clipped) / n,
                (w.contact.touching - before.touching) / n, (w.contact.predicted - before.predicted) / n,
                (w.contact.rebuilds - before.rebuilds) / n);
    std::printf(" \"stage_share\": {");
    bool first = true;
    for (int k = 0; k < stage_count; ++k) {
      const double t = w.stage_seconds[static_cast<std::size_t>(k)];
      if (t <= 0) continue;
      std::printf("%s\"%s\": %.4f", first ? "" : ", ", stage_name(k), t / total);
      first = false;
    }
    std::printf("},\n \"checksum\": \"%016llx\"}\n", static_cast<unsigned long long>(checksum(s)));
  } catch (const std::exception& e) {
    std::cerr << "bench_real_case: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
