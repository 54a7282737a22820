// Peak-load events and statistics on synthetic sawtooth records whose
// events and statistics are known by hand.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ice/analysis.hpp"
#include "ice/run_file.hpp"

using namespace ice;

namespace {

constexpr double dt = 0.1;     // s between load samples
constexpr double speed = 0.05;  // m/s, so L = 0.005 t
constexpr int lead = 10;        // samples before contact (F = 0)
constexpr int tooth = 51;       // samples per tooth: base .. peak, then drop
constexpr double base = 20.0;   // N

// 10 samples of F = 0, then teeth rising linearly from `base` to each peak in
// 50 steps and dropping back to `base` in one sample, then 10 samples at base.
FLRecord sawtooth(const std::vector<double>& peaks) {
  FLRecord r;
  r.structure = "plane";
  r.width = 4.6;
  std::vector<double> F(lead, 0.0);
  for (double p : peaks)
    for (int j = 0; j < tooth; ++j) F.push_back(base + (p - base) * j / 50.0);
  for (int j = 0; j < 10; ++j) F.push_back(base);
  for (std::size_t i = 0; i < F.size(); ++i) {
    r.time.push_back(dt * static_cast<double>(i));
    r.pushed_length.push_back(speed * dt * static_cast<double>(i));
    r.horizontal.push_back(F[i]);
    r.vertical.push_back(0.5 * F[i]);
    r.lateral.push_back(0.0);
  }
  return r;
}

}  // namespace

TEST_CASE("load record signs: F = -force_x, V = -force_z, lateral = force_y", "[analysis]") {
  LoadRecord loads;
  loads.time = {0.0, 1.0};
  loads.pushed_length = {0.0, 0.05};
  loads.force = {{Vec3(1, 2, 3), Vec3(-300, 7, -120)}, {Vec3(0, 0, 0), Vec3(-500, -4, -200)}};
  const FLRecord r = fl_record(loads, 1, "plane", 4.6);
  CHECK(r.horizontal == std::vector<double>{300.0, 500.0});
  CHECK(r.vertical == std::vector<double>{120.0, 200.0});
  CHECK(r.lateral == std::vector<double>{7.0, -4.0});
  CHECK(r.width == 4.6);
  CHECK_THROWS_AS(fl_record(loads, 2, "none", 1.0), Error);
  loads.force[1][1].x() = std::nan("");
  CHECK_THROWS_WITH(fl_record(loads, 1, "plane", 4.6), Catch::Contains("sample 1") && Catch::Contains("not finite"));
}

TEST_CASE("a sawtooth gives exactly its peak events", "[analysis]") {
  const std::vector<double> peaks = {100, 150, 200, 250};
  const FLRecord r = sawtooth(peaks);
  const std::vector<PeakEvent> ev = find_peak_events(r);
  REQUIRE(ev.size() == 4);
  for (int k = 0; k < 4; ++k) {
    const std::size_t s = lead + tooth * k;  // first sample of tooth k (F = base)
    CAPTURE(k);
    CHECK(ev[k].start == (k == 0 ? lead - 1 : s));  // the first rise starts from the last F = 0 sample
    CHECK(ev[k].peak == s + 50);
    CHECK(ev[k].end == s + 51);
    CHECK(ev[k].peak_force == peaks[k]);
    CHECK(ev[k].end_force == base);
    CHECK(ev[k].drop_ratio == Approx((peaks[k] - base) / peaks[k]).epsilon(1e-14));
    CHECK(ev[k].peak_time == Approx(dt * (s + 50)).epsilon(1e-14));
    CHECK(ev[k].peak_length == Approx(speed * dt * (s + 50)).epsilon(1e-14));
    CHECK(ev[k].end_time == Approx(dt * (s + 51)).epsilon(1e-14));
  }
}

TEST_CASE("event thresholds: drop ratio, drop time, peak size, no drop at the end", "[analysis]") {
  SECTION("drops below the ratio are not events") {
    // Drop ratio of tooth k: (P - 20) / P = 0.8, 0.867, 0.9, 0.92.
    EventThresholds th;
    th.min_drop_ratio = 0.88;
    CHECK(find_peak_events(sawtooth({100, 150, 200, 250}), th).size() == 2);
  }
  SECTION("small peaks are rejected by the absolute and relative peak thresholds") {
    EventThresholds th;
    th.min_peak_force = 160.0;
    CHECK(find_peak_events(sawtooth({100, 150, 200, 250}), th).size() == 2);
    th = {};
    th.min_peak_fraction = 0.5;  // of 1000 N
    const auto ev = find_peak_events(sawtooth({100, 1000, 400, 600}), th);
    REQUIRE(ev.size() == 2);
    CHECK(ev[0].peak_force == 1000.0);
    CHECK(ev[1].peak_force == 600.0);
    // The 400 N tooth is not an event: the 600 N rise starts at the last
    // lowest F since the 1000 N event, the base after the 400 N tooth.
    CHECK(ev[0].end == lead + 2 * tooth);
    CHECK(ev[1].start == lead + 3 * tooth);
  }
  SECTION("a slow decline is abrupt only for a long enough drop window") {
    FLRecord r;
    // Rise to 100 N over 5 s, then fall linearly to 0 over 10 s (100 samples).
    for (int i = 0; i <= 200; ++i) {
      const double t = dt * i;
      const double F = i <= 50 ? 2.0 * i : std::max(0.0, 100.0 - (i - 50) * 1.0);
      r.time.push_back(t);
      r.pushed_length.push_back(speed * t);
      r.horizontal.push_back(F);
      r.vertical.push_back(0.0);
      r.lateral.push_back(0.0);
    }
    EventThresholds th;
    th.max_drop_time = 2.05;  // falls 20 % in 2 s: below the 0.3 ratio
    CHECK(find_peak_events(r, th).empty());
    th.max_drop_time = 4.05;  // falls 40 % in 4 s
    const auto ev = find_peak_events(r, th);
    REQUIRE(ev.size() == 1);
    CHECK(ev[0].end == 90);  // lowest F within 4 s of the peak at sample 50
    CHECK(ev[0].drop_ratio == Approx(0.4).epsilon(1e-12));
  }
  SECTION("a second bump during the drop window is its own event") {
    // 0 -> 100 N over 2 s, down to 40 N over 1 s, up to 90 N over 1 s, down
    // to 10 N over 1 s, then flat: all within one 5 s drop window.
    FLRecord r;
    const std::vector<std::pair<double, double>> knots = {{0, 0}, {2, 100}, {3, 40}, {4, 90}, {5, 10}, {9, 10}};
    for (int i = 0; i <= 90; ++i) {
      const double t = 0.1 * i;
      std::size_t k = 1;
      while (knots[k].first < t - 1e-12) ++k;
      const auto [t0, f0] = knots[k - 1];
      const auto [t1, f1] = knots[k];
      r.time.push_back(t);
      r.pushed_length.push_back(speed * t);
      r.horizontal.push_back(f0 + (f1 - f0) * (t - t0) / (t1 - t0));
      r.vertical.push_back(0.0);
      r.lateral.push_back(0.0);
    }
    const auto ev = find_peak_events(r);
    REQUIRE(ev.size() == 2);
    CHECK(ev[0].peak == 20);
    CHECK(ev[0].end == 30);  // the lowest F before F climbs back above 70 N
    CHECK(ev[0].drop_ratio == Approx(0.6).epsilon(1e-12));
    CHECK(ev[1].start == 30);
    CHECK(ev[1].peak == 40);
    CHECK(ev[1].end == 50);
    CHECK(ev[1].peak_force == Approx(90.0).epsilon(1e-12));
  }
  SECTION("a peak without a drop before the record ends is not an event") {
    FLRecord r = sawtooth({100, 200});
    // Replace the trailing base samples by a rise that ends at the record's end.
    for (int j = 0; j < 10; ++j) r.horizontal[r.size() - 10 + j] = 50.0 + 20.0 * j;
    const auto ev = find_peak_events(r);
    CHECK(ev.size() == 2);
  }
  SECTION("bad thresholds are errors") {
    EventThresholds th;
    th.min_drop_ratio = 0.0;
    CHECK_THROWS_AS(find_peak_events(sawtooth({100}), th), Error);
    th = {};
    th.max_drop_time = -1.0;
    CHECK_THROWS_AS(find_peak_events(sawtooth({100}), th), Error);
  }
}

TEST_CASE("ripple on the rises adds no events and moves no peak", "[analysis]") {
  FLRecord r = sawtooth({100, 150, 200, 250});
  // 2 % ripple at 2.5 samples per period: many local maxima, tiny drops.
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r.horizontal[i] > 0.0) r.horizontal[i] *= 1.0 + 0.02 * std::sin(2.0 * pi * i / 2.5);
  const auto ev = find_peak_events(r);
  REQUIRE(ev.size() == 4);
  for (int k = 0; k < 4; ++k) CHECK(std::abs(static_cast<double>(ev[k].peak) - (lead + tooth * k + 50)) <= 2.0);
}

TEST_CASE("statistics of the sawtooth against hand computation", "[analysis]") {
  const FLRecord r = sawtooth({100, 150, 200, 250});
  const auto ev = find_peak_events(r);
  const FLStatistics s = fl_statistics(r, ev);
  const std::size_t n = lead + 4 * tooth + 10;  // 224
  CHECK(s.samples == n);
  CHECK(s.duration == Approx(dt * (n - 1)).epsilon(1e-14));
  CHECK(s.max_force == 250.0);
  CHECK(s.max_force_time == Approx(dt * (lead + 3 * tooth + 50)).epsilon(1e-14));
  // Each tooth sums to 51 * 20 + (P - 20) * 25.5; the tail adds 10 * 20.
  const double sum = 4 * 51 * 20.0 + 25.5 * (80 + 130 + 180 + 230) + 200.0;
  CHECK(s.mean_force == Approx(sum / n).epsilon(1e-13));
  CHECK(s.mean_force_in_contact == Approx(sum / (n - lead)).epsilon(1e-13));
  CHECK(s.max_line_load == Approx(250.0 / 4.6 / 1e3).epsilon(1e-13));
  CHECK(s.mean_line_load == Approx(sum / n / 4.6 / 1e3).epsilon(1e-13));
  CHECK(s.max_vertical == 125.0);
  CHECK(s.mean_vertical == Approx(0.5 * sum / n).epsilon(1e-13));
  CHECK(s.event_count == 4);
  CHECK(s.contact_fraction == Approx(double(n - lead) / n).epsilon(1e-14));
  // Peaks grow by 50 N every 51 samples of 0.1 s at 0.05 m/s = 0.255 m.
  REQUIRE(s.peak_trend_valid);
  CHECK(s.peak_trend_slope == Approx(50.0 / (tooth * dt * speed)).epsilon(1e-12));
  CHECK(s.peak_trend_sign == 1);
  const double L0 = speed * dt * (lead + 50);
  CHECK(s.peak_trend_intercept == Approx(100.0 - s.peak_trend_slope * L0).epsilon(1e-12));
  CHECK(std::isnan(s.weight_correlation));

  const FLStatistics down = fl_statistics(sawtooth({300, 250, 200}), find_peak_events(sawtooth({300, 250, 200})));
  CHECK(down.peak_trend_sign == -1);
  const FLStatistics one = fl_statistics(sawtooth({300}), find_peak_events(sawtooth({300})));
  CHECK_FALSE(one.peak_trend_valid);
  CHECK(one.peak_trend_sign == 0);
}

TEST_CASE("correlation with the supported ice weight", "[analysis]") {
  FLRecord r = sawtooth({100, 150});
  for (double f : r.horizontal) r.supported_weight.push_back(3.0 * f + 7.0);
  CHECK(fl_statistics(r, {}).weight_correlation == Approx(1.0).epsilon(1e-12));
  for (double& w : r.supported_weight) w = -w;
  CHECK(fl_statistics(r, {}).weight_correlation == Approx(-1.0).epsilon(1e-12));
  // Orthogonal series: cos and sin over whole periods.
  std::vector<double> a, b;
  for (int i = 0; i < 100; ++i) a.push_back(std::cos(2 * pi * i / 100.0)), b.push_back(std::sin(2 * pi * i / 100.0));
  CHECK(std::abs(pearson_correlation(a, b)) < 1e-12);
  CHECK(std::isnan(pearson_correlation({1, 1, 1}, {1, 2, 3})));
  // A constant whose mean rounds (0.1 x 10 / 10 != 0.1 in floating point) is still constant.
  CHECK(std::isnan(pearson_correlation(std::vector<double>(10, 0.1), {1, 2, 3, 4, 5, 6, 7, 8, 9, 10})));
}

namespace {

// The event rules applied by direct scans: the reference for the fast search.
std::vector<PeakEvent> events_by_direct_scan(const FLRecord& r, const EventThresholds& th) {
  const std::vector<double>& F = r.horizontal;
  const std::size_t n = F.size();
  const double min_peak = std::max(th.min_peak_force, th.min_peak_fraction * *std::max_element(F.begin(), F.end()));
  std::vector<PeakEvent> out;
  std::size_t previous_end = 0;
  bool have_previous = false;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (have_previous && i <= previous_end) continue;
    if (!(F[i] > F[i - 1] && F[i] >= F[i + 1]) || !(F[i] > 0.0) || F[i] < min_peak) continue;
    const double level = (1.0 - th.min_drop_ratio) * F[i];
    std::size_t j = i + 1, low = 0;
    bool crossed = false;
    for (; j < n && r.time[j] - r.time[i] <= th.max_drop_time; ++j) {
      if (!crossed && F[j] > F[i]) break;   // a higher peak before the drop
      if (crossed && F[j] > level) break;   // the next rise
      if (!crossed && F[j] <= level) crossed = true, low = j;
      if (crossed && F[j] < F[low]) low = j;
    }
    if (!crossed) continue;
    std::size_t start = have_previous ? previous_end : 0;
    for (std::size_t k = start; k <= i; ++k)
      if (F[k] <= F[start]) start = k;
    PeakEvent e;
    e.start = start, e.peak = i, e.end = low;
    out.push_back(e);
    previous_end = low;
    have_previous = true;
  }
  return out;
}

}  // namespace

TEST_CASE("the fast event search agrees with direct scans on a noisy record", "[analysis]") {
  // Rising teeth of varying length with multiplicative noise from a fixed
  // linear congruential sequence, plateaus, slow and abrupt drops.
  FLRecord r;
  std::uint64_t state = 12345;
  auto uniform = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  double level = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double phase = std::fmod(i * 0.0037 + 0.3 * std::sin(i * 0.001), 1.0);
    level = phase < 0.8 ? 100.0 + 900.0 * phase : (i % 3 == 0 ? 0.5 * level : level);
    r.time.push_back(0.01 * i);
    r.pushed_length.push_back(0.0005 * i);
    r.horizontal.push_back(std::round(level * (1.0 + 0.1 * (uniform() - 0.5))));  // rounding makes ties
    r.vertical.push_back(0.0);
    r.lateral.push_back(0.0);
  }
  for (double drop_time : {0.05, 0.5, 3.0}) {
    for (double ratio : {0.05, 0.3}) {
      EventThresholds th;
      th.max_drop_time = drop_time;
      th.min_drop_ratio = ratio;
      const auto fast = find_peak_events(r, th);
      const auto slow = events_by_direct_scan(r, th);
      CAPTURE(drop_time, ratio);
      REQUIRE(fast.size() == slow.size());
      CHECK(fast.size() > 5);
      for (std::size_t k = 0; k < fast.size(); ++k) {
        CHECK(fast[k].start == slow[k].start);
        CHECK(fast[k].peak == slow[k].peak);
        CHECK(fast[k].end == slow[k].end);
      }
    }
  }
}
