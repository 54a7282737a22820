#include <algorithm>

#include "ice/analysis.hpp"

namespace ice {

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

  std::size_t previous_end = 0;  // the first rise starts at the record start
  bool have_previous = false;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (have_previous && i <= previous_end) continue;
    if (!(F[i] > F[i - 1] && F[i] >= F[i + 1])) continue;  // first sample of a local maximum
    if (!(F[i] > 0.0) || F[i] < min_peak) continue;
    // Lowest F after the peak, within the drop time, before F exceeds the peak.
    std::size_t low = i;
    for (std::size_t j = i + 1; j < n && r.time[j] - r.time[i] <= th.max_drop_time; ++j) {
      if (F[j] > F[i]) break;
      if (F[j] < F[low]) low = j;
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
