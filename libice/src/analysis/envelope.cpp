#include <algorithm>
#include <cmath>
#include <string>

#include "ice/analysis.hpp"

namespace ice {

namespace {

double median_spacing(const std::vector<double>& L) {
  std::vector<double> d;
  for (std::size_t i = 1; i < L.size(); ++i)
    if (L[i] > L[i - 1]) d.push_back(L[i] - L[i - 1]);
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

Envelope fl_envelope(const std::vector<FLRecord>& records, double dL) {
  if (records.empty()) throw Error("envelope needs at least one run");
  double lo = 0.0, hi = 0.0, finest = 0.0;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const std::vector<double>& L = records[r].pushed_length;
    if (L.empty()) throw Error("envelope: run " + std::to_string(r + 1) + " has no load samples");
    for (std::size_t i = 1; i < L.size(); ++i)
      if (L[i] < L[i - 1])
        throw Error("envelope: pushed length decreases at sample " + std::to_string(i) + " of run " +
                    std::to_string(r + 1));
    lo = r == 0 ? L.front() : std::min(lo, L.front());
    hi = r == 0 ? L.back() : std::max(hi, L.back());
    const double m = median_spacing(L);
    if (m > 0.0) finest = finest > 0.0 ? std::min(finest, m) : m;
  }
  if (dL <= 0.0) dL = finest;
  if (!(dL > 0.0)) throw Error("envelope: no run advances in L, so there is no L grid");
  const double eps = 1e-9;
  const auto k0 = static_cast<long long>(std::ceil(lo / dL - eps));
  const auto k1 = static_cast<long long>(std::floor(hi / dL + eps));
  if (k1 - k0 > 20'000'000) throw Error("envelope: L step " + std::to_string(dL) + " m gives too many grid points");

  Envelope env;
  env.dL = dL;
  for (long long k = k0; k <= k1; ++k) env.length.push_back(static_cast<double>(k) * dL);
  const std::size_t m = env.length.size();
  env.min.assign(m, 0.0);
  env.max.assign(m, 0.0);
  env.mean.assign(m, 0.0);
  env.runs.assign(m, 0);
  std::vector<double> sum(m, 0.0);
  for (const FLRecord& rec : records) {  // fixed order: deterministic sums
    const std::vector<double> F = interpolate(rec.pushed_length, rec.horizontal, env.length);
    const double a = rec.pushed_length.front() - eps * dL, b = rec.pushed_length.back() + eps * dL;
    for (std::size_t k = 0; k < m; ++k) {
      if (env.length[k] < a || env.length[k] > b) continue;
      if (env.runs[k] == 0) {
        env.min[k] = env.max[k] = F[k];
      } else {
        env.min[k] = std::min(env.min[k], F[k]);
        env.max[k] = std::max(env.max[k], F[k]);
      }
      sum[k] += F[k];
      ++env.runs[k];
    }
  }
  for (std::size_t k = 0; k < m; ++k) env.mean[k] = env.runs[k] ? sum[k] / env.runs[k] : 0.0;
  return env;
}

}  // namespace ice
