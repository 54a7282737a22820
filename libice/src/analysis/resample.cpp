#include <algorithm>
#include <cmath>
#include <string>

#include "ice/analysis.hpp"

namespace ice {

std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& xq) {
  if (x.size() != y.size() || x.empty()) throw Error("interpolate: empty or mismatched series");
  std::vector<double> out(xq.size());
  for (std::size_t q = 0; q < xq.size(); ++q) {
    // First sample beyond xq: its predecessor is the last sample at or before xq.
    const auto j = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xq[q]) - x.begin());
    if (j == 0) {
      out[q] = y.front();
    } else if (j == x.size()) {
      out[q] = y.back();
    } else {
      const std::size_t i = j - 1;
      const double s = (xq[q] - x[i]) / (x[j] - x[i]);  // x[j] > x[i] by construction
      out[q] = y[i] + s * (y[j] - y[i]);
    }
  }
  return out;
}

FLRecord resample(const FLRecord& r, double dL) {
  if (!(dL > 0.0) || !std::isfinite(dL)) throw Error("resample step dL must be a positive length in metres");
  if (r.size() == 0) throw Error("cannot resample an empty record");
  const std::vector<double>& L = r.pushed_length;
  for (std::size_t i = 1; i < L.size(); ++i)
    if (L[i] < L[i - 1])
      throw Error("pushed length L decreases at sample " + std::to_string(i) + " (" + std::to_string(L[i - 1]) +
                  " -> " + std::to_string(L[i]) + " m); cannot resample in L");
  // Grid points k dL inside [L0, L1]; the small slack keeps a record that
  // starts exactly on a grid point from losing it to rounding.
  const double eps = 1e-9;
  const auto k0 = static_cast<long long>(std::ceil(L.front() / dL - eps));
  const auto k1 = static_cast<long long>(std::floor(L.back() / dL + eps));
  FLRecord out;
  out.structure = r.structure;
  out.width = r.width;
  for (long long k = k0; k <= k1; ++k) out.pushed_length.push_back(static_cast<double>(k) * dL);
  if (out.pushed_length.empty())
    throw Error("record spans L = " + std::to_string(L.front()) + " .. " + std::to_string(L.back()) +
                " m, shorter than one resample step");
  out.time = interpolate(L, r.time, out.pushed_length);
  out.horizontal = interpolate(L, r.horizontal, out.pushed_length);
  out.vertical = interpolate(L, r.vertical, out.pushed_length);
  out.lateral = interpolate(L, r.lateral, out.pushed_length);
  if (!r.supported_weight.empty()) out.supported_weight = interpolate(L, r.supported_weight, out.pushed_length);
  if (!r.ride_up_height.empty()) out.ride_up_height = interpolate(L, r.ride_up_height, out.pushed_length);
  return out;
}

}  // namespace ice
