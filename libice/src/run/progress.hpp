// Progress on stderr: a one-line bar redrawn in place on a terminal, plain
// periodic lines otherwise (logs, batch jobs).
#pragma once
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace ice {

class Progress {
 public:
  Progress(std::ostream& out, bool enabled, bool tty, double t_start, double t_end);
  // Call every step; draws at most every 0.25 s (TTY) or 10 s (plain).
  void update(double time, double pushed_length, std::int64_t broken_beams, std::int64_t steps_done);
  void finish(double time, double pushed_length, std::int64_t broken_beams, std::int64_t steps_done);
  static std::string duration(double seconds);  // "1h02m", "3m05s", "12.3s"

 private:
  void draw(double time, double pushed_length, std::int64_t broken, std::int64_t steps, bool final);
  std::ostream& out_;
  bool enabled_, tty_;
  double t_start_, t_end_;
  std::chrono::steady_clock::time_point wall_start_, last_draw_;
};

}  // namespace ice
