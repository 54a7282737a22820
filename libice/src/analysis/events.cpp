#include <algorithm>

#include "ice/analysis.hpp"

namespace ice {

namespace {

// Range-minimum queries over F (index of the lowest value, the first one if
// tied), so that the drop search costs O(log n) per candidate even when a
// run stores every time step and the drop window spans 10^5 samples.
class RangeMin {
 public:
  explicit RangeMin(const std::vector<double>& v) : v_(v), n_(v.size()), tree_(2 * v.size()) {
    for (std::size_t i = 0; i < n_; ++i) tree_[n_ + i] = i;
    for (std::size_t i = n_ - 1; i >= 1; --i) tree_[i] = better(tree_[2 * i], tree_[2 * i + 1]);
  }
  // Lowest in [lo, hi] (inclusive, lo <= hi).
  std::size_t query(std::size_t lo, std::size_t hi) const {
    std::size_t best = lo;
    for (std::size_t l = lo + n_, r = hi + n_ + 1; l < r; l /= 2, r /= 2) {
      if (l & 1) best = better(best, tree_[l++]);
      if (r & 1) best = better(best, tree_[--r]);
    }
    return best;
  }

 private:
  std::size_t better(std::size_t a, std::size_t b) const {
    return v_[a] < v_[b] || (v_[a] == v_[b] && a < b) ? a : b;
  }
  const std::vector<double>& v_;
  std::size_t n_;
  std::vector<std::size_t> tree_;
};

// next_greater[i]: the first j > i with F[j] > F[i], or n.
std::vector<std::size_t> next_greater(const std::vector<double>& F) {
  std::vector<std::size_t> out(F.size(), F.size()), stack;
  for (std::size_t j = 0; j < F.size(); ++j) {
    while (!stack.empty() && F[j] > F[stack.back()]) out[stack.back()] = j, stack.pop_back();
    stack.push_back(j);
  }
  return out;
}

}  // namespace

std::vector<PeakEvent> find_peak_events(const FLRecord& r, const EventThresholds& th) {
  if (!(th.min_drop_ratio > 0.0) || th.min_drop_ratio > 1.0)
    throw Error("event drop ratio must be in (0, 1]");
  if (!(th.max_drop_time > 0.0)) throw Error("event drop time must be positive (seconds)");
  if (th.min_peak_fraction < 0.0 || th.min_peak_fraction > 1.0)
    throw Error("event peak fraction must be in [0, 1]");
  const std::vector<double>& F = r.horizontal;
  const std::size_t n = F.size();
  std::vector<PeakEvent> events;
  if (n < 3) return events;
  const double record_max = *std::max_element(F.begin(), F.end());
  const double min_peak = std::max(th.min_peak_force, th.min_peak_fraction * record_max);

  const RangeMin lowest(F);
  const std::vector<std::size_t> greater = next_greater(F);
  std::size_t window_end = 0;  // last sample within max_drop_time of the candidate (monotone in i)
  std::size_t previous_end = 0;  // the first rise starts at the record start
  bool have_previous = false;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (have_previous && i <= previous_end) continue;
    if (!(F[i] > F[i - 1] && F[i] >= F[i + 1])) continue;  // first sample of a local maximum
    if (!(F[i] > 0.0) || F[i] < min_peak) continue;
    // Lowest F after the peak, within the drop time, before F exceeds the peak.
    window_end = std::max(window_end, i);
    while (window_end + 1 < n && r.time[window_end + 1] - r.time[i] <= th.max_drop_time) ++window_end;
    const std::size_t last = std::min(window_end, greater[i] - 1);
    std::size_t low = i;
    if (last > i) {
      const std::size_t j = lowest.query(i + 1, last);
      if (F[j] < F[i]) low = j;
    }
    const double drop_ratio = (F[i] - F[low]) / F[i];
    if (low == i || drop_ratio < th.min_drop_ratio) continue;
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
    e.drop_ratio = drop_ratio;
    events.push_back(e);
    previous_end = low;
    have_previous = true;
  }
  return events;
}

}  // namespace ice
