// icefl's algorithms on records the size of a full validation run: 330 s
// with a load sample every time step (dt = 1e-4 s, 3.3 million samples).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "ice/analysis.hpp"

namespace {

// Sawtooth-like load with 10 % noise, 0.05 m/s drive.
ice::FLRecord synthetic_run(std::size_t n, double dt, std::uint64_t seed) {
  ice::FLRecord r;
  r.structure = "plane";
  r.width = 4.6;
  std::uint64_t s = seed;
  for (std::size_t i = 0; i < n; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double noise = static_cast<double>(s >> 11) / 9007199254740992.0 - 0.5;
    const double t = dt * static_cast<double>(i), L = 0.05 * t;
    const double phase = std::fmod(L / 1.3 + 0.1 * std::sin(L), 1.0);
    r.time.push_back(t);
    r.pushed_length.push_back(L);
    r.horizontal.push_back((500.0 + 200.0 * L) * (0.3 + phase) * (1.0 + 0.1 * noise));
    r.vertical.push_back(0.4 * r.horizontal.back());
    r.lateral.push_back(0.0);
  }
  return r;
}

void BM_peak_events(benchmark::State& state) {
  const auto r = synthetic_run(static_cast<std::size_t>(state.range(0)), 1e-4, 1);
  for (auto _ : state) benchmark::DoNotOptimize(ice::find_peak_events(r));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_peak_events)->Arg(3'300'000)->Unit(benchmark::kMillisecond);

void BM_lowpass(benchmark::State& state) {
  const auto r = synthetic_run(static_cast<std::size_t>(state.range(0)), 1e-4, 2);
  for (auto _ : state) benchmark::DoNotOptimize(ice::lowpass(r.horizontal, 1e4, 5.0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_lowpass)->Arg(3'300'000)->Unit(benchmark::kMillisecond);

// Nine runs (the paper's ensemble) with a load sample every 1e-3 s, on the
// default grid (their sample spacing in L, 50 um).
void BM_envelope_nine_runs(benchmark::State& state) {
  std::vector<ice::FLRecord> runs;
  for (int k = 0; k < 9; ++k) runs.push_back(synthetic_run(330'000, 1e-3, 10 + k));
  for (auto _ : state) benchmark::DoNotOptimize(ice::fl_envelope(runs));
  state.SetItemsProcessed(state.iterations() * 9 * 330'000);
}
BENCHMARK(BM_envelope_nine_runs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
