#include <algorithm>
#include <limits>

#include "ice/analysis.hpp"

namespace ice {

namespace {

constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// Minimum and maximum of F over power-of-two blocks, to find "the first
// sample in [lo, hi] at or below x" and "... above x" in O(log n), so the
// search costs O(n log n) even when a run stores every time step and the
// drop window spans 10^5 samples.
class RangeTree {
 public:
  explicit RangeTree(const std::vector<double>& v) : n_(v.size()) {
    while (size_ < n_) size_ *= 2;
    const double inf = std::numeric_limits<double>::infinity();
    min_.assign(2 * size_, inf);
    max_.assign(2 * size_, -inf);
    for (std::size_t i = 0; i < n_; ++i) min_[size_ + i] = max_[size_ + i] = v[i];
    for (std::size_t k = size_ - 1; k >= 1; --k) {
      min_[k] = std::min(min_[2 * k], min_[2 * k + 1]);
      max_[k] = std::max(max_[2 * k], max_[2 * k + 1]);
    }
  }
  std::size_t first_at_most(std::size_t lo, std::size_t hi, double x) const {
    return lo > hi ? none : find(1, 0, size_ - 1, lo, hi, x, true);
  }
  std::size_t first_above(std::size_t lo, std::size_t hi, double x) const {
    return lo > hi ? none : find(1, 0, size_ - 1, lo, hi, x, false);
  }
  double min(std::size_t lo, std::size_t hi) const {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t l = lo + size_, r = hi + size_ + 1; l < r; l /= 2, r /= 2) {
      if (l & 1) m = std::min(m, min_[l++]);
      if (r & 1) m = std::min(m, min_[--r]);
    }
    return m;
  }

 private:
  std::size_t find(std::size_t k, std::size_t nl, std::size_t nr, std::size_t lo, std::size_t hi, double x,
                   bool at_most) const {
    if (nr < lo || nl > hi) return none;
    if (at_most ? !(min_[k] <= x) : !(max_[k] > x)) return none;
    if (nl == nr) return nl;
    const std::size_t mid = nl + (nr - nl) / 2;
    const std::size_t left = find(2 * k, nl, mid, lo, hi, x, at_most);
    return left != none ? left : find(2 * k + 1, mid + 1, nr, lo, hi, x, at_most);
  }
  std::size_t n_, size_ = 1;
  std::vector<double> min_, max_;
};

}  // namespace

void check_thresholds(const EventThresholds& th) {
  if (!(th.min_drop_ratio > 0.0) || th.min_drop_ratio > 1.0)
    throw Error("--drop-ratio (event drop ratio) must be in (0, 1], not " + std::to_string(th.min_drop_ratio));
  if (!(th.max_drop_time > 0.0)) throw Error("--drop-time (event drop time) must be positive (seconds)");
  if (!(th.min_peak_fraction >= 0.0) || th.min_peak_fraction > 1.0)
    throw Error("--min-peak-fraction (event peak fraction) must be in [0, 1], not " + std::to_string(th.min_peak_fraction));
  if (!(th.min_peak_force >= 0.0)) throw Error("--min-peak must be a force >= 0 N");
}

std::vector<PeakEvent> find_peak_events(const FLRecord& r, const EventThresholds& th) {
  check_thresholds(th);
  const std::vector<double>& F = r.horizontal;
  const std::size_t n = F.size();
  std::vector<PeakEvent> events;
  if (n < 3) return events;
  const double record_max = *std::max_element(F.begin(), F.end());
  const double min_peak = std::max(th.min_peak_force, th.min_peak_fraction * record_max);
  const RangeTree tree(F);

  std::size_t window_end = 0;  // last sample within max_drop_time of the candidate (monotone in i)
  std::size_t previous_end = 0;
  bool have_previous = false;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (have_previous && i <= previous_end) continue;
    if (!(F[i] > F[i - 1] && F[i] >= F[i + 1])) continue;  // first sample of a local maximum
    if (!(F[i] > 0.0) || F[i] < min_peak) continue;
    window_end = std::max(window_end, i);
    while (window_end + 1 < n && r.time[window_end + 1] - r.time[i] <= th.max_drop_time) ++window_end;
    // The drop: F reaches the drop level within the window, before it
    // exceeds the peak again ...
    const double level = (1.0 - th.min_drop_ratio) * F[i];
    const std::size_t higher = tree.first_above(i + 1, n - 1, F[i]);
    const std::size_t search_end = std::min(window_end, higher == none ? n - 1 : higher - 1);
    const std::size_t crossing = tree.first_at_most(i + 1, search_end, level);
    if (crossing == none) continue;
    // ... and ends at the lowest F before F climbs back above the drop level
    // (the next rise) or the window closes.
    const std::size_t rebound = tree.first_above(crossing + 1, n - 1, level);
    const std::size_t last = std::min(window_end, rebound == none ? n - 1 : rebound - 1);
    const std::size_t low = tree.first_at_most(crossing, last, tree.min(crossing, last));
    // The rise starts at the lowest F since the previous event (last one if tied).
    std::size_t start = have_previous ? previous_end : 0;
    for (std::size_t k = start; k <= i; ++k)
      if (F[k] <= F[start]) start = k;
    PeakEvent e;
    e.start = start;
    e.peak = i;
    e.end = low;
    e.start_time = r.time[start];
    e.start_length = r.pushed_length[start];
    e.start_force = F[start];
    e.peak_time = r.time[i];
    e.peak_length = r.pushed_length[i];
    e.peak_force = F[i];
    e.end_time = r.time[low];
    e.end_length = r.pushed_length[low];
    e.end_force = F[low];
    e.drop_ratio = (F[i] - F[low]) / F[i];
    events.push_back(e);
    previous_end = low;
    have_previous = true;
  }
  return events;
}

}  // namespace ice
