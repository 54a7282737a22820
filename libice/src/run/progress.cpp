#include "run/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ice {

Progress::Progress(std::ostream& out, bool enabled, bool tty, double t_start, double t_end)
    : out_(out), enabled_(enabled), tty_(tty), t_start_(t_start), t_end_(t_end) {
  wall_start_ = last_draw_ = std::chrono::steady_clock::now();
}

std::string Progress::duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  return buf;
}

void Progress::update(double time, double pushed_length, std::int64_t broken, std::int64_t steps) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since < (tty_ ? 0.25 : 10.0)) return;
  last_draw_ = now;
  draw(time, pushed_length, broken, steps, false);
}

void Progress::finish(double time, double pushed_length, std::int64_t broken, std::int64_t steps) {
  if (!enabled_) return;
  draw(time, pushed_length, broken, steps, true);
}

void Progress::draw(double time, double L, std::int64_t broken, std::int64_t steps, bool final) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const double span = t_end_ - t_start_;
  const double frac = span > 0 ? std::clamp((time - t_start_) / span, 0.0, 1.0) : 1.0;
  const double rate = wall > 0 ? steps / wall : 0.0;
  const double eta = frac > 0 ? wall * (1 - frac) / frac : -1;
  // Shown: the share of the whole run (a resumed run starts where it was);
  // the ETA comes from this session's pace.
  const double done = t_end_ > 0 ? std::clamp(time / t_end_, 0.0, 1.0) : 1.0;
  // (the sum of the steps may end a rounding error short of t_end: 100 %, not 99 %)
  const int percent = time >= t_end_ - 1e-9 * std::max(1.0, t_end_) ? 100 : static_cast<int>(100 * done);
  char info[200];
  std::snprintf(info, sizeof info, "t = %.3f / %.3f s  L = %.3f m  %.0f steps/s  %s %s  broken beams %lld", time,
                t_end_, L, rate, final ? "wall" : "ETA", duration(final ? wall : eta).c_str(),
                static_cast<long long>(broken));
  if (tty_) {
    const int width = 24, filled = static_cast<int>(done * width);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(width - filled), '.');
    out_ << "\r[" << bar << "] " << percent << "%  " << info << "\033[K";
    if (final) out_ << "\n";
  } else {
    out_ << "icesim: " << percent << "%  " << info << "\n";
  }
  out_.flush();
}

}  // namespace ice
