#include <algorithm>
#include <cmath>
#include <limits>

#include "ice/analysis.hpp"

namespace ice {

LinearFit least_squares_line(const std::vector<double>& x, const std::vector<double>& y) {
  LinearFit fit;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return fit;
  // Centred sums: well conditioned when x is far from 0.
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  fit.valid = true;
  return fit;
}

double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return nan;
  // A constant series has no correlation (its rounded mean would leave
  // spurious deviations of a few ulp that the sums below would correlate).
  auto constant = [n](const std::vector<double>& v) { return std::all_of(v.begin(), v.begin() + n, [&](double a) { return a == v[0]; }); };
  if (constant(x) || constant(y)) return nan;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) return nan;
  return sxy / std::sqrt(sxx * syy);
}

FLStatistics fl_statistics(const FLRecord& r, const std::vector<PeakEvent>& events, double contact_threshold) {
  const std::size_t n = r.size();
  if (n == 0) throw Error("no load samples to take statistics of");
  FLStatistics s;
  s.samples = n;
  s.duration = r.time.back() - r.time.front();
  s.length_start = r.pushed_length.front();
  s.length_end = r.pushed_length.back();

  std::size_t imax = 0;
  double sum = 0.0, sum_contact = 0.0, sum_v = 0.0;
  std::size_t in_contact = 0;
  s.max_vertical = r.vertical[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (r.horizontal[i] > r.horizontal[imax]) imax = i;  // first maximum
    sum += r.horizontal[i];
    sum_v += r.vertical[i];
    s.max_vertical = std::max(s.max_vertical, r.vertical[i]);
    const double magnitude = std::sqrt(r.horizontal[i] * r.horizontal[i] + r.vertical[i] * r.vertical[i] +
                                       r.lateral[i] * r.lateral[i]);
    if (magnitude > contact_threshold) {
      ++in_contact;
      sum_contact += r.horizontal[i];
    }
  }
  s.max_force = r.horizontal[imax];
  s.max_force_time = r.time[imax];
  s.max_force_length = r.pushed_length[imax];
  s.mean_force = sum / static_cast<double>(n);
  s.mean_vertical = sum_v / static_cast<double>(n);
  s.mean_force_in_contact = in_contact ? sum_contact / static_cast<double>(in_contact) : 0.0;
  s.contact_fraction = static_cast<double>(in_contact) / static_cast<double>(n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (r.width > 0.0) {
    s.max_line_load = s.max_force / r.width / 1e3;
    s.mean_line_load = s.mean_force / r.width / 1e3;
  } else {
    s.max_line_load = s.mean_line_load = nan;
  }

  s.event_count = events.size();
  std::vector<double> L, F;
  for (const PeakEvent& e : events) L.push_back(e.peak_length), F.push_back(e.peak_force);
  const LinearFit trend = least_squares_line(L, F);
  s.peak_trend_valid = trend.valid;
  s.peak_trend_slope = trend.valid ? trend.slope : nan;
  s.peak_trend_intercept = trend.valid ? trend.intercept : nan;
  s.peak_trend_sign = !trend.valid ? 0 : (trend.slope > 0.0 ? 1 : (trend.slope < 0.0 ? -1 : 0));

  s.weight_correlation = r.supported_weight.size() == n ? pearson_correlation(r.horizontal, r.supported_weight) : nan;
  s.max_ride_up_height = s.max_ride_up_length = nan;
  if (r.ride_up_height.size() == n && n > 0) {
    const auto top = std::max_element(r.ride_up_height.begin(), r.ride_up_height.end());
    s.max_ride_up_height = *top;
    s.max_ride_up_length = r.pushed_length[static_cast<std::size_t>(top - r.ride_up_height.begin())];
  }
  return s;
}

}  // namespace ice
