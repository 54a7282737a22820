// Run time against error on the analytic verification cases: each scenario
// of tests/verification/*_scenario.hpp (the same set-ups the tests assert
// on) run at a sweep of the settings that trade speed for accuracy (time
// step as a fraction of the stable limit, element size, the broad phase's
// Verlet skin), on one thread.
//
//   bench_runtime_error [--quick] [SCENARIO ...]
//       SCENARIO: cantilever, strip, heave, impact, incline (default: all)
//       --quick: a few cheap settings, to check the pipeline in seconds
//
// Prints one JSON line per run: scenario, setting, value, default (the
// value the test uses), dt_s, steps, error (relative, against the closed
// form; "measure" says which) and cpu_s (process CPU time per run; runs
// under 0.2 s are repeated, "repeats" times). Driven by
// tests/bench/runtime_error.sh (`make runtime-error`).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "verification/cantilever_scenario.hpp"
#include "verification/floating_strip_scenario.hpp"
#include "verification/heave_scenario.hpp"
#include "verification/impact_scenario.hpp"
#include "verification/incline_scenario.hpp"

using namespace ice;

namespace {

struct Outcome {
  double error = 0.0;  // relative, >= 0
  double dt = 0.0;     // [s]
  long steps = 0;
};

// One setting of one scenario: its name, the values to try and the test's.
struct Sweep {
  std::string setting;
  std::vector<double> values, quick_values;
  double default_value;
  std::function<Outcome(double)> run;
};

struct Scenario {
  std::string name, measure;
  std::vector<Sweep> sweeps;
};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Slender cantilever, L = 1 m, b = 0.1 m, h = 0.045 m (the test's).
Scenario cantilever_scenario() {
  auto run = [](double dx, double dt_fraction) {
    const int n = static_cast<int>(std::lround(1.0 / dx)) + 1;
    const test::CantileverResult r = test::cantilever(n, dx, 0.1, 0.045, dt_fraction);
    return Outcome{std::abs(r.simulated / r.analytic - 1.0), r.dt, r.steps};
  };
  return {"cantilever",
          "|tip deflection / Timoshenko - 1|",
          {{"dt_fraction", {0.2, 0.4, 0.8, 0.95}, {}, time_step_safety_factor,
            [run](double f) { return run(0.05, f); }},
           {"element_m", {0.2, 0.1, 0.05, 0.025}, {0.2, 0.1}, 0.05,
            [run](double dx) { return run(dx, time_step_safety_factor); }}}};
}

// Floating strip, edge line load 5 N/m, uncalibrated, against Hetenyi's
// beam solution (E): the largest profile error over the first 1.2 m.
Scenario strip_scenario() {
  auto run = [](double dx, double dt_fraction) {
    test::Strip st = test::floating_strip(false, false, test::strip::rho_i, test::strip::h, 3.6, dx, dt_fraction);
    const test::Profile p = test::loaded_profile(st, 5.0, test::beta_beam(st.m.beam_material.youngs_modulus));
    return Outcome{p.max_error, st.m.dt, p.steps};
  };
  const double h = test::strip::h;
  return {"strip",
          "max |w - w_Hetenyi| / w_edge over 1.2 m",
          {{"dt_fraction", {0.4, 0.8, 0.95}, {}, time_step_safety_factor,
            [run, h](double f) { return run(h, f); }},
           {"element_m", {0.5 * h, h, 2 * h, 4 * h, 0.24}, {4 * h, 0.24}, h,
            [run](double dx) { return run(dx, time_step_safety_factor); }}}};
}

// Free heave of a slab, no drag: frequency against sqrt(rho_w g/(rho_i h)).
Scenario heave_scenario() {
  auto run = [](double dt, double side) {
    test::Slab sl = test::released_slab(0.001, 0.0, dt, side);
    const double draft = test::slab::rho_i / sl.m.water.density * test::slab::h;
    const double omega = std::sqrt(sl.m.water.density * sl.m.gravity / (test::slab::rho_i * test::slab::h));
    const test::Heave r = test::heave(sl, draft, 3.0);
    return Outcome{r.omega > 0 ? std::abs(r.omega / omega - 1.0) : 1.0, dt, r.steps};
  };
  return {"heave",
          "|omega / sqrt(rho_w g/(rho_i h)) - 1|",
          {{"dt_s", {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 4e-3}, {2e-4, 2e-3}, 2e-4, [run](double dt) { return run(dt, 0.5); }},
           {"element_m", {0.25, 0.5, 1.0}, {0.5}, 0.5, [run](double side) { return run(2e-4, side); }}}};
}

// Undamped frictionless impact of two prisms: kinetic energy after against before.
Scenario impact_scenario() {
  auto run = [](double dt_fraction, double R, double skin) {
    const contact_test::Impact r = contact_test::impact(0.0, dt_fraction, R, skin);
    const double error = r.separated ? std::abs(r.energy_after / r.energy_before - 1.0) : 1.0;
    return Outcome{error, r.dt, r.steps};
  };
  return {"impact",
          "|E_after / E_before - 1|",
          {{"dt_fraction", {0.1, 0.25, 0.5, 0.8, 0.95}, {0.25, 0.8}, 0.25, [run](double f) { return run(f, 0.1, 0.0); }},
           {"element_m", {0.05, 0.1, 0.2}, {0.1}, 0.1, [run](double R) { return run(0.25, R, 0.0); }},
           {"skin_m", {0.002, 0.0, 0.05}, {0.0, 0.05}, 0.0, [run](double skin) { return run(0.25, 0.1, skin); }}}};
}

// Block sliding on a 19.8 deg slope: acceleration against g (sin - mu cos).
Scenario incline_scenario() {
  auto run = [](double dt_fraction, double L, double skin) {
    contact_test::Slope sl = contact_test::slope(19.8, BodyRole::ice_cover, dt_fraction, L, skin);
    const contact_test::Sliding r = contact_test::sliding(sl, 19.8);
    return Outcome{std::abs(r.acceleration / r.expected - 1.0), sl.m.dt, r.steps};
  };
  return {"incline",
          "|a / g (sin - mu cos) - 1|",
          {{"dt_fraction", {0.25, 0.5, 0.8, 0.95}, {0.8}, 0.5, [run](double f) { return run(f, 0.2, 0.0); }},
           {"element_m", {0.1, 0.2, 0.4}, {}, 0.2, [run](double L) { return run(0.5, L, 0.0); }},
           {"skin_m", {0.002, 0.0, 0.05}, {}, 0.0, [run](double skin) { return run(0.5, 0.2, skin); }}}};
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::set<std::string> chosen;
  const std::vector<Scenario> all = {cantilever_scenario(), strip_scenario(), heave_scenario(), impact_scenario(),
                                     incline_scenario()};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--quick") {
      quick = true;
      continue;
    }
    bool known = false;
    for (const Scenario& s : all) known = known || s.name == a;
    if (!known) {
      std::cerr << "bench_runtime_error: error: unknown scenario '" << a
                << "' (cantilever, strip, heave, impact, incline; or --quick)\n";
      return 2;
    }
    chosen.insert(a);
  }
  omp_set_num_threads(1);
  for (const Scenario& s : all) {
    if (!chosen.empty() && !chosen.count(s.name)) continue;
    for (const Sweep& w : s.sweeps)
      for (double v : quick ? w.quick_values : w.values) {
        // Cheap runs are repeated to 0.2 s of CPU time, for a time above the clock's resolution.
        const double start = cpu_seconds();
        Outcome o;
        int repeats = 0;
        do {
          o = w.run(v);
          ++repeats;
        } while (cpu_seconds() - start < 0.2 && repeats < 1000);
        const double cpu = (cpu_seconds() - start) / repeats;
        std::printf("{\"scenario\": \"%s\", \"setting\": \"%s\", \"value\": %.6g, \"default\": %s, \"dt_s\": %.6g, "
                    "\"steps\": %ld, \"error\": %.6g, \"measure\": \"%s\", \"cpu_s\": %.4g, \"repeats\": %d}\n",
                    s.name.c_str(), w.setting.c_str(), v, v == w.default_value ? "true" : "false", o.dt, o.steps,
                    o.error, s.measure.c_str(), cpu, repeats);
        std::fflush(stdout);
      }
  }
  return 0;
}
