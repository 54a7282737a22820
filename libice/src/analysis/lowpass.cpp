#include <algorithm>
#include <cmath>
#include <sstream>

#include "ice/analysis.hpp"

namespace ice {

namespace {

// Second-order Butterworth low-pass, bilinear transform with the cutoff
// pre-warped so the digital gain at the cutoff equals the analogue one.
struct Biquad {
  double b0, b1, b2, a1, a2;
};

Biquad butterworth2(double sample_rate, double cutoff) {
  const double K = std::tan(pi * cutoff / sample_rate);
  const double r2 = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + r2 * K + K * K);
  Biquad q;
  q.b0 = K * K * norm;
  q.b1 = 2.0 * q.b0;
  q.b2 = q.b0;
  q.a1 = 2.0 * (K * K - 1.0) * norm;
  q.a2 = (1.0 - r2 * K + K * K) * norm;
  return q;
}

// One pass (transposed direct form II), started at the steady state of a
// constant input equal to x[0] so the pass adds no start-up transient.
void run_pass(const Biquad& q, std::vector<double>& x) {
  const double x0 = x.front();
  double z1 = (1.0 - q.b0) * x0;
  double z2 = (q.b2 - q.a2) * x0;
  for (double& v : x) {
    const double in = v;
    const double out = q.b0 * in + z1;
    z1 = q.b1 * in - q.a1 * out + z2;
    z2 = q.b2 * in - q.a2 * out;
    v = out;
  }
}

}  // namespace

std::vector<double> lowpass(const std::vector<double>& signal, double sample_rate, double cutoff) {
  if (!(sample_rate > 0.0) || !std::isfinite(sample_rate)) throw Error("low-pass filter: sample rate must be positive");
  if (!(cutoff > 0.0) || !(cutoff < 0.5 * sample_rate)) {
    std::ostringstream m;
    m << "low-pass cutoff " << cutoff << " Hz must be above 0 and below the Nyquist frequency "
      << 0.5 * sample_rate << " Hz of the load samples";
    throw Error(m.str());
  }
  const std::size_t n = signal.size();
  if (n < 2) return signal;
  const auto periods = static_cast<std::size_t>(std::ceil(3.0 * sample_rate / cutoff));
  const std::size_t pad = std::min(n - 1, periods);
  // Odd reflection about each end keeps the value and the slope continuous.
  std::vector<double> x;
  x.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) x.push_back(2.0 * signal.front() - signal[k]);
  x.insert(x.end(), signal.begin(), signal.end());
  for (std::size_t k = 1; k <= pad; ++k) x.push_back(2.0 * signal.back() - signal[n - 1 - k]);
  const Biquad q = butterworth2(sample_rate, cutoff);
  run_pass(q, x);
  std::reverse(x.begin(), x.end());
  run_pass(q, x);
  std::reverse(x.begin(), x.end());
  return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(pad),
                             x.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

FLRecord lowpass(const FLRecord& r, double cutoff) {
  const std::size_t n = r.size();
  if (n < 2) throw Error("low-pass filter needs at least 2 load samples");
  const double duration = r.time.back() - r.time.front();
  if (!(duration > 0.0)) throw Error("low-pass filter: load sample times do not advance");
  const double step = duration / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = r.time[i] - r.time[i - 1];
    if (std::abs(dt - step) > 1e-6 * step) {
      std::ostringstream m;
      m << "low-pass filter needs load samples uniform in time; step " << dt << " s at sample " << i
        << " differs from the mean step " << step << " s";
      throw Error(m.str());
    }
  }
  const double rate = 1.0 / step;
  FLRecord out = r;
  out.horizontal = lowpass(r.horizontal, rate, cutoff);
  out.vertical = lowpass(r.vertical, rate, cutoff);
  out.lateral = lowpass(r.lateral, rate, cutoff);
  if (!r.supported_weight.empty()) out.supported_weight = lowpass(r.supported_weight, rate, cutoff);
  return out;
}

}  // namespace ice
