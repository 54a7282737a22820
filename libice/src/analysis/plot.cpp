// Plots through gnuplot: a generated script with inline data blocks, run as
// a subprocess; the picture goes to an AtomicPath temporary.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ice/analysis.hpp"
#include "ice/util/atomic_file.hpp"

namespace ice {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && std::equal(tail.rbegin(), tail.rend(), s.rbegin(),
                                               [](char a, char b) { return std::tolower(a) == b; });
}

// A gnuplot single-quoted string: '' stands for one quote.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string terminal_for(const std::string& path) {
  if (ends_with(path, ".png")) return "set terminal pngcairo size 900,500 enhanced font 'Sans,11'";
  if (ends_with(path, ".svg")) return "set terminal svg size 900,500 dynamic enhanced font 'Sans,11'";
  // Print: 160 x 90 mm (a page-wide figure) with 8 pt text, vector throughout.
  if (ends_with(path, ".pdf")) return "set terminal pdfcairo size 16cm,9cm enhanced font 'Sans,8'";
  throw Error("plot file '" + path + "' must end in .png, .svg or .pdf");
}

}  // namespace

void check_plot_file(const std::string& path) { (void)terminal_for(path); }

namespace {

struct ForceScale {
  double factor;            // divide newtons by this
  std::string unit;
};
ForceScale scale_for(double max_abs) {
  if (max_abs >= 1e3) return {1e3, "kN"};
  return {1.0, "N"};
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.8g", v);
  return buf;
}

void datablock(std::ostringstream& s, const std::string& name, const std::vector<double>& x,
               const std::vector<double>& y, double y_factor) {
  s << '$' << name << " << EOD\n";
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) s << num(x[i]) << ' ' << num(y[i] / y_factor) << '\n';
  s << "EOD\n";
}

// Long records are drawn from their minimum and maximum in each of 4000
// index bins (in sample order), which keeps every peak and drop visible and
// gnuplot fast; short ones are drawn as they are.
void record_block(std::ostringstream& s, const std::string& name, const std::vector<double>& x,
                  const std::vector<double>& y, double y_factor) {
  const std::size_t n = x.size(), bins = 4000;
  if (n <= 2 * bins) return datablock(s, name, x, y, y_factor);
  std::vector<double> dx, dy;
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t lo = b * n / bins, hi = (b + 1) * n / bins;  // [lo, hi)
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (y[i] < y[imin]) imin = i;
      if (y[i] > y[imax]) imax = i;
    }
    for (std::size_t i : {std::min(imin, imax), std::max(imin, imax)}) dx.push_back(x[i]), dy.push_back(y[i]);
  }
  datablock(s, name, dx, dy, y_factor);
}

// The legend goes below the plot, where it covers no data.
void axes(std::ostringstream& s, const ForceScale& fs, double width) {
  s << "set xlabel 'L, length of ice pushed [m]'\nset autoscale xfix\n";
  s << "set ylabel 'F, horizontal ice load [" << fs.unit << "]'\n";
  s << "set grid lc rgb '#dddddd'\nset key outside below horizontal center\nset ytics nomirror\n";
  if (width > 0.0) s << "set y2label 'F / w, line load [kN/m]  (w = " << num(width) << " m)'\n";
}

// Runs gnuplot on the script; the picture is written to `temporary`.
void run_gnuplot(const std::string& script, const std::string& target) {
  char script_path[] = "/tmp/icefl-plot-XXXXXX";
  char log_path[] = "/tmp/icefl-log-XXXXXX";
  const int sfd = mkstemp(script_path);
  const int lfd = mkstemp(log_path);
  if (sfd < 0 || lfd < 0) throw Error("cannot create a temporary file for gnuplot");
  {
    std::ofstream f(script_path);
    f << script;
  }
  close(sfd);
  const pid_t pid = fork();
  if (pid < 0) {
    close(lfd);
    unlink(script_path), unlink(log_path);
    throw Error("cannot start gnuplot");
  }
  if (pid == 0) {
    dup2(lfd, STDERR_FILENO);
    dup2(lfd, STDOUT_FILENO);
    execlp("gnuplot", "gnuplot", script_path, static_cast<char*>(nullptr));
    _exit(127);
  }
  close(lfd);
  int status = 0;
  waitpid(pid, &status, 0);
  std::string first;
  {
    std::ifstream log(log_path);
    std::string line;
    while (std::getline(log, line))
      if (line.find_first_not_of(" \t^") != std::string::npos && first.empty()) first = line;
  }
  unlink(script_path);
  unlink(log_path);
  if (!WIFEXITED(status) || WEXITSTATUS(status) == 127)
    throw Error("gnuplot is not installed (needed for --plot; Debian: apt-get install gnuplot-nox)");
  if (WEXITSTATUS(status) != 0)
    throw Error("gnuplot failed to plot '" + target + "': " + (first.empty() ? "no message" : first));
}

// The line-load axis (y2 = F / width in kN/m, as icefl's summary gives it)
// gets its own round ticks: plot once on the null terminal to learn the y
// range, then set y2's range from it and plot for real (gnuplot's linked
// axes would put y2 ticks at y's positions). y_factor: newtons per y unit.
void render(const std::string& path, const std::string& body, const std::string& plot, double width,
            double y_factor) {
  const std::string terminal = terminal_for(path);
  AtomicPath out(path);
  std::ostringstream s;
  s << "set encoding utf8\n" << body;
  if (width > 0.0) {
    s << "set terminal unknown\n" << plot << "\n";
    const std::string to_line_load = "*" + num(y_factor / 1e3) + "/" + num(width);
    s << "set yrange [GPVAL_Y_MIN:GPVAL_Y_MAX]\nset y2range [GPVAL_Y_MIN" << to_line_load << ":GPVAL_Y_MAX"
      << to_line_load << "]\nset y2tics\n";
  }
  s << terminal << "\nset output " << quoted(out.temporary()) << "\n" << plot << "\nunset output\n";
  run_gnuplot(s.str(), path);
  std::ifstream check(out.temporary(), std::ios::binary | std::ios::ate);
  if (!check || check.tellg() <= 0) throw Error("gnuplot wrote no picture to '" + path + "'");
  out.commit();
}

}  // namespace

void plot_fl(const std::string& path, const FLRecord& r, const std::vector<PeakEvent>& events,
             const PlotOptions& opt) {
  if (r.size() == 0) throw Error("nothing to plot: the record is empty");
  // The scale follows the record analysed (and the reference), not the
  // faint unfiltered one behind it, whose one-sample spikes would flatten
  // the curve: those are clipped at the top, and the legend says so.
  double max_abs = 0.0, lo = 0.0, hi = 0.0;
  for (double f : r.horizontal) max_abs = std::max(max_abs, std::abs(f)), lo = std::min(lo, f), hi = std::max(hi, f);
  if (opt.reference)
    for (double f : opt.reference->force) max_abs = std::max(max_abs, std::abs(f)), lo = std::min(lo, f), hi = std::max(hi, f);
  const ForceScale fs = scale_for(max_abs);
  std::ostringstream s;
  if (!opt.title.empty()) s << "set title " << quoted(opt.title) << " noenhanced\n";
  axes(s, fs, r.width);
  bool clipped = false;
  if (opt.background && opt.background->size() > 0 && hi > lo) {
    const double margin = 0.08 * (hi - lo);
    const double top = hi + margin, bottom = lo < 0.0 ? lo - margin : 0.0;
    for (double f : opt.background->horizontal) clipped = clipped || f > top || f < bottom;
    s << "set yrange [" << num(bottom / fs.factor) << ":" << num(top / fs.factor) << "]\n";
  }
  record_block(s, "fl", r.pushed_length, r.horizontal, fs.factor);
  std::vector<double> pl, pf, el, ef;
  for (const PeakEvent& e : events) {
    pl.push_back(e.peak_length), pf.push_back(e.peak_force);
    el.push_back(e.end_length), ef.push_back(e.end_force);
  }
  std::string plots;
  if (opt.background && opt.background->size() > 0) {
    record_block(s, "bg", opt.background->pushed_length, opt.background->horizontal, fs.factor);
    plots += std::string("$bg using 1:2 with lines lw 1 lc rgb '#bbbbbb' title ") +
             (clipped ? "'unfiltered (clipped at the frame)'" : "'unfiltered'") + ", ";
  }
  const bool over_raw = opt.background && opt.background->size() > 0;  // (drawn bold over the faint raw record)
  plots += std::string("$fl using 1:2 with lines lw ") + (over_raw ? "2" : "1.2") + " lc rgb '#1f4e9c' title " +
           quoted("F, " + r.structure) + " noenhanced";
  if (!events.empty()) {
    datablock(s, "peaks", pl, pf, fs.factor);
    datablock(s, "ends", el, ef, fs.factor);
    plots += ", $peaks using 1:2 with points pt 9 ps 1.4 lc rgb '#d62728' title 'event peak'";
    plots += ", $ends using 1:2 with points pt 11 ps 1.2 lc rgb '#ff7f0e' title 'end of drop'";
  }
  if (opt.reference) {
    datablock(s, "ref", opt.reference->length, opt.reference->force, fs.factor);
    plots += ", $ref using 1:2 with lines lw 1.5 dt 2 lc rgb '#222222' title " + quoted(opt.reference->label) +
             " noenhanced";
  }
  render(path, s.str(), "plot " + plots, r.width, fs.factor);
}

void plot_envelope(const std::string& path, const Envelope& env, double width, const PlotOptions& opt) {
  std::vector<double> L, lo, hi, mean;
  double max_abs = 0.0;
  int most_runs = 0;
  for (std::size_t k = 0; k < env.length.size(); ++k) {
    if (env.runs[k] == 0) continue;
    L.push_back(env.length[k]), lo.push_back(env.min[k]), hi.push_back(env.max[k]), mean.push_back(env.mean[k]);
    max_abs = std::max({max_abs, std::abs(env.min[k]), std::abs(env.max[k])});
    most_runs = std::max(most_runs, env.runs[k]);
  }
  if (L.empty()) throw Error("nothing to plot: the envelope is empty");
  if (opt.reference)
    for (double f : opt.reference->force) max_abs = std::max(max_abs, std::abs(f));
  const ForceScale fs = scale_for(max_abs);
  std::ostringstream s;
  if (!opt.title.empty()) s << "set title " << quoted(opt.title) << " noenhanced\n";
  axes(s, fs, width);
  // Long envelopes are drawn per bin of grid points: lowest min, highest
  // max, and the mean at the bin's middle point.
  const std::size_t n = L.size(), bins = n > 8000 ? 4000 : n;
  s << "$env << EOD\n";
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t a = b * n / bins, e = (b + 1) * n / bins;
    double bl = lo[a], bh = hi[a];
    for (std::size_t k = a; k < e; ++k) bl = std::min(bl, lo[k]), bh = std::max(bh, hi[k]);
    const std::size_t mid = (a + e) / 2;
    s << num(L[mid]) << ' ' << num(bl / fs.factor) << ' ' << num(bh / fs.factor) << ' ' << num(mean[mid] / fs.factor)
      << '\n';
  }
  s << "EOD\n";
  std::string plots = "$env using 1:2:3 with filledcurves fc rgb '#9ecae1' fs solid 0.7 noborder title " +
                      quoted("min-max envelope, " + std::to_string(most_runs) + " runs") +
                      ", $env using 1:4 with lines lw 1.4 lc rgb '#08519c' title 'mean'";
  if (opt.reference) {
    datablock(s, "ref", opt.reference->length, opt.reference->force, fs.factor);
    plots += ", $ref using 1:2 with lines lw 1.5 dt 2 lc rgb '#222222' title " + quoted(opt.reference->label) +
             " noenhanced";
  }
  render(path, s.str(), "plot " + plots, width, fs.factor);
}

}  // namespace ice
