// Resampling, the low-pass filter and ensemble envelopes on signals with
// known answers.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/analysis.hpp"

using namespace ice;

namespace {

FLRecord record_of(const std::vector<double>& t, double speed, double (*force)(double L)) {
  FLRecord r;
  r.structure = "plane";
  r.width = 2.0;
  for (double ti : t) {
    const double L = speed * ti;
    r.time.push_back(ti);
    r.pushed_length.push_back(L);
    r.horizontal.push_back(force(L));
    r.vertical.push_back(0.25 * force(L));
    r.lateral.push_back(-1.0);
  }
  return r;
}

std::vector<double> uniform_times(int n, double dt, double t0 = 0.0) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(t0 + dt * i);
  return t;
}

}  // namespace

TEST_CASE("interpolation: exact at samples, linear between, clamped outside, last of repeated x", "[analysis]") {
  const std::vector<double> x = {0.0, 1.0, 1.0, 3.0};
  const std::vector<double> y = {0.0, 10.0, 20.0, 40.0};
  const auto v = interpolate(x, y, {-1.0, 0.0, 0.25, 1.0, 2.0, 3.0, 5.0});
  CHECK(v == std::vector<double>{0.0, 0.0, 2.5, 20.0, 30.0, 40.0, 40.0});
}

TEST_CASE("resampling to a fixed dL reproduces a straight line and bounds a curve's error", "[analysis]") {
  // L from 0.013 m to 0.013 + 0.05 * 19.48 = 0.987 m in irregular steps.
  std::vector<double> t;
  for (int i = 0; i <= 487; ++i) t.push_back(0.26 + 0.04 * i + 0.015 * std::sin(1.7 * i));
  const FLRecord line = record_of(t, 0.05, [](double L) { return 300.0 + 1200.0 * L; });
  const FLRecord r = resample(line, 0.1);
  REQUIRE(r.size() == 9);  // 0.1 .. 0.9
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double L = 0.1 * static_cast<double>(k + 1);
    CHECK(r.pushed_length[k] == Approx(L).epsilon(1e-15));
    CHECK(r.horizontal[k] == Approx(300.0 + 1200.0 * L).epsilon(1e-12));
    CHECK(r.vertical[k] == Approx(0.25 * (300.0 + 1200.0 * L)).epsilon(1e-12));
    CHECK(r.time[k] == Approx(L / 0.05).epsilon(1e-12));
    CHECK(r.lateral[k] == -1.0);
  }
  CHECK(r.width == 2.0);
  CHECK(r.structure == "plane");

  // F = 1000 sin(2 pi L): linear interpolation errs by at most h^2/8 max|F''|.
  const FLRecord wave = record_of(uniform_times(1001, 0.2), 0.05, [](double L) { return 1000.0 * std::sin(2 * pi * L); });
  const FLRecord w = resample(wave, 0.0137);
  const double h = 0.01, bound = h * h / 8.0 * 1000.0 * 4.0 * pi * pi;
  double worst = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k)
    worst = std::max(worst, std::abs(w.horizontal[k] - 1000.0 * std::sin(2 * pi * w.pushed_length[k])));
  CHECK(worst <= bound);
  CHECK(worst > 0.1 * bound);  // the grid does not just hit the samples

  CHECK_THROWS_AS(resample(line, 0.0), Error);
  CHECK_THROWS_AS(resample(line, -0.1), Error);
  FLRecord back = line;
  back.pushed_length[5] = 0.0;
  CHECK_THROWS_AS(resample(back, 0.1), Error);
}

TEST_CASE("low-pass filter: DC and ramps pass, gain 1/2 at the cutoff, zero phase", "[analysis]") {
  const double fs = 100.0, fc = 2.0;  // Hz
  const int n = 4000;
  // Gain of the forward-backward second-order Butterworth with pre-warping.
  auto gain = [&](double f) {
    const double r = std::tan(pi * f / fs) / std::tan(pi * fc / fs);
    return 1.0 / (1.0 + r * r * r * r);
  };
  std::vector<double> dc(n, 7.5), ramp(n);
  for (int i = 0; i < n; ++i) ramp[i] = 3.0 + 0.01 * i;
  for (double v : lowpass(dc, fs, fc)) REQUIRE(v == Approx(7.5).epsilon(1e-12));
  const auto rf = lowpass(ramp, fs, fc);
  for (int i = 0; i < n; ++i) REQUIRE(rf[i] == Approx(ramp[i]).margin(1e-6));

  for (double f : {0.2, 2.0, 8.0}) {
    std::vector<double> s(n);
    for (int i = 0; i < n; ++i) s[i] = std::cos(2 * pi * f * i / fs);
    const auto y = lowpass(s, fs, fc);
    // Interior, away from the padded ends: y = gain * s, in phase.
    double worst = 0.0;
    for (int i = 1000; i < 3000; ++i) worst = std::max(worst, std::abs(y[i] - gain(f) * s[i]));
    CAPTURE(f, gain(f));
    CHECK(worst < 1e-3 * std::max(gain(f), 1e-2));
  }
  CHECK(gain(2.0) == Approx(0.5).epsilon(1e-14));

  CHECK_THROWS_AS(lowpass(dc, fs, 50.0), Error);  // at Nyquist
  CHECK_THROWS_AS(lowpass(dc, fs, 0.0), Error);

  // On a record: only F, V, lateral are filtered; the cutoff is in Hz of time.
  // 20 Hz ripple through a 1 Hz cutoff: gain 3.5e-6. Within a few 1/cutoff
  // of the ends the odd reflection about an end value off the mean leaves a
  // decaying step, so check 5 s away from them.
  FLRecord r = record_of(uniform_times(2000, 0.01), 0.05, [](double L) { return 100.0; });
  for (std::size_t i = 0; i < r.size(); ++i) r.horizontal[i] += std::cos(2 * pi * 20.0 * r.time[i]);
  const FLRecord fr = lowpass(r, 1.0);
  CHECK(fr.time == r.time);
  double worst = 0.0;
  for (std::size_t i = 500; i < 1500; ++i) worst = std::max(worst, std::abs(fr.horizontal[i] - 100.0));
  CHECK(worst < 1e-5);
  r.time[10] += 0.003;  // not uniform in time
  CHECK_THROWS_AS(lowpass(r, 1.0), Error);
}

TEST_CASE("envelope of shifted copies is the band between the extreme shifts", "[analysis]") {
  auto base = [](double L) { return 100.0 + 50.0 * L; };
  std::vector<FLRecord> runs;
  for (double shift : {-10.0, 0.0, 25.0}) {
    FLRecord r = record_of(uniform_times(401, 0.1), 0.05, base);  // L 0 .. 2 m every 5 mm
    for (double& f : r.horizontal) f += shift;
    runs.push_back(r);
  }
  // A fourth run that only covers L = 1 .. 2 m, 60 N above the base.
  FLRecord late = record_of(uniform_times(201, 0.1, 20.0), 0.05, base);
  for (double& f : late.horizontal) f += 60.0;
  runs.push_back(late);

  const Envelope env = fl_envelope(runs, 0.05);
  REQUIRE(env.length.size() == 41);
  for (std::size_t k = 0; k < env.length.size(); ++k) {
    const double L = 0.05 * static_cast<double>(k);
    CAPTURE(L);
    CHECK(env.length[k] == Approx(L).margin(1e-15));
    const bool late_covers = L >= 1.0 - 1e-12;
    CHECK(env.runs[k] == (late_covers ? 4 : 3));
    CHECK(env.min[k] == Approx(base(L) - 10.0).epsilon(1e-12));
    CHECK(env.max[k] == Approx(base(L) + (late_covers ? 60.0 : 25.0)).epsilon(1e-12));
    CHECK(env.mean[k] == Approx(base(L) + (late_covers ? 75.0 / 4 : 15.0 / 3)).epsilon(1e-12));
  }
  // Default step: the finest median spacing, 5 mm.
  CHECK(fl_envelope(runs).dL == Approx(0.005).epsilon(1e-9));
  CHECK_THROWS_AS(fl_envelope({}), Error);
}
