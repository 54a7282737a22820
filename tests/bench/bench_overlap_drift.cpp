// How much a touching pair's overlap changes from step to step in a real
// rubble pile, and how well the last steps predict the next ones: the
// measure of whether the narrow phase could compute a pair's exact overlap
// only every few steps and extrapolate between (docs/performance.md, "What
// is left to gain: the overlaps from step to step"). Not a timing.
//
//   bench_overlap_drift CHECKPOINT [WARMUP] [STEPS]      (defaults 20, 200)
//
// Steps the scene WARMUP steps, then STEPS more, keeping every touching
// pair's elastic overlap volume V and contact area A after each step (the
// pair's history, s.contacts). For the pairs touching at consecutive steps,
// prints one JSON object: per kind (crushed: the pair carries a crushing
// cut; uncut) the relative change per step |X(n+1) - X(n)| / X(n+1) and, for
// k steps ahead, the error of holding X(n) and of extrapolating linearly
// from X(n-1) and X(n), both relative to X(n+k): the 50th, 90th and 99th
// percentiles, and the total error over the total of X (sum |error| /
// sum X(n+k), which weighs each pair by its size, as its force does).
// Steps where the pair's cut moved (it crushed) are counted apart: there
// the overlap would have to be computed anyway.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "checkpoint_scene.hpp"
#include "ice/step.hpp"
#include "ice/workspace.hpp"

using namespace ice;

namespace {

struct Sample {
  long step;
  double volume, area;
  bool crushed, cut_moved;
};

// Errors of one quantity for one kind of pair.
struct Errors {
  std::vector<double> relative;  // |error| / X
  double sum_error = 0.0, sum_value = 0.0;
  void add(double error, double value) {
    relative.push_back(std::abs(error) / value);
    sum_error += std::abs(error);
    sum_value += value;
  }
  double percentile(double p) {
    if (relative.empty()) return NAN;
    std::sort(relative.begin(), relative.end());
    const std::size_t i = std::min(relative.size() - 1, static_cast<std::size_t>(p * relative.size()));
    return relative[i];
  }
  std::string json() {
    char buf[256];
    std::snprintf(buf, sizeof buf, "{\"n\": %zu, \"p50\": %.3g, \"p90\": %.3g, \"p99\": %.3g, \"total\": %.3g}",
                  relative.size(), percentile(0.5), percentile(0.9), percentile(0.99),
                  sum_value > 0.0 ? sum_error / sum_value : NAN);
    return buf;
  }
};

constexpr int horizons[] = {1, 2, 4, 8, 16};
constexpr int nh = static_cast<int>(sizeof(horizons) / sizeof(horizons[0]));

struct KindErrors {
  Errors change_v, change_a;
  Errors hold_v[nh], hold_a[nh], linear_v[nh], linear_a[nh];
  long steps = 0, cut_moved = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: bench_overlap_drift CHECKPOINT [WARMUP] [STEPS]\n";
    return 2;
  }
  try {
    const long warmup = argc > 2 ? std::stol(argv[2]) : 20;
    const long steps = argc > 3 ? std::stol(argv[3]) : 200;
    auto [m, s] = bench::load_checkpoint_scene(argv[1]);
    Workspace w;
    w.resize(m);
    for (long k = 0; k < warmup; ++k) step(m, s, w);
    std::map<std::uint64_t, std::vector<Sample>> pairs;
    for (long n = 0; n < steps; ++n) {
      step(m, s, w);
      for (const ContactPair& h : s.contacts) {
        if (!h.touching || !(h.previous_volume > 0.0) || !(h.previous_area > 0.0)) continue;
        const std::uint64_t key = (static_cast<std::uint64_t>(h.a) << 32) | static_cast<std::uint32_t>(h.b);
        pairs[key].push_back({n, h.previous_volume, h.previous_area, h.cut_body >= 0, h.cut_moved});
      }
    }
    KindErrors kinds[2];  // [0] uncut, [1] crushed
    for (auto& [key, series] : pairs) {
      for (std::size_t i = 0; i + 1 < series.size(); ++i) {
        const Sample &x0 = series[i], &x1 = series[i + 1];
        if (x1.step != x0.step + 1) continue;
        KindErrors& e = kinds[x1.crushed ? 1 : 0];
        ++e.steps;
        if (x1.cut_moved) {
          ++e.cut_moved;
          continue;
        }
        e.change_v.add(x1.volume - x0.volume, x1.volume);
        e.change_a.add(x1.area - x0.area, x1.area);
      }
      // k ahead of sample i, from samples i - 1 and i, with no step missing
      // and no crushing step in between.
      for (std::size_t i = 1; i < series.size(); ++i) {
        const Sample &prev = series[i - 1], &now = series[i];
        if (now.step != prev.step + 1) continue;
        for (int h = 0; h < nh; ++h) {
          const int k = horizons[h];
          if (i + k >= series.size() || series[i + k].step != now.step + k) continue;
          bool clean = true;
          for (int j = 1; j <= k; ++j) clean = clean && !series[i + j].cut_moved;
          if (!clean) continue;
          const Sample& later = series[i + k];
          KindErrors& e = kinds[later.crushed ? 1 : 0];
          e.hold_v[h].add(now.volume - later.volume, later.volume);
          e.hold_a[h].add(now.area - later.area, later.area);
          e.linear_v[h].add(now.volume + k * (now.volume - prev.volume) - later.volume, later.volume);
          e.linear_a[h].add(now.area + k * (now.area - prev.area) - later.area, later.area);
        }
      }
    }
    std::printf("{\"checkpoint\": \"%s\", \"t_s\": %.4f, \"dt_s\": %g, \"warmup\": %ld, \"steps\": %ld, \"pairs\": %zu",
                argv[1], s.time, m.dt, warmup, steps, pairs.size());
    const char* names[2] = {"uncut", "crushed"};
    for (int kind = 0; kind < 2; ++kind) {
      KindErrors& e = kinds[kind];
      std::printf(",\n \"%s\": {\"pair_steps\": %ld, \"cut_moved\": %ld,\n  \"change_per_step\": {\"V\": %s, \"A\": %s}",
                  names[kind], e.steps, e.cut_moved, e.change_v.json().c_str(), e.change_a.json().c_str());
      for (int h = 0; h < nh; ++h)
        std::printf(",\n  \"ahead_%d\": {\"hold_V\": %s, \"hold_A\": %s,\n             \"linear_V\": %s, \"linear_A\": %s}",
                    horizons[h], e.hold_v[h].json().c_str(), e.hold_a[h].json().c_str(), e.linear_v[h].json().c_str(),
                    e.linear_a[h].json().c_str());
      std::printf("}");
    }
    std::printf("}\n");
  } catch (const std::exception& e) {
    std::cerr << "bench_overlap_drift: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
