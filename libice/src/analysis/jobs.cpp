// icefl's two commands as library calls: one run's F-L record with its
// statistics, events and plot; and the envelope of an ensemble of runs.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ice/analysis.hpp"
#include "ice/util/atomic_file.hpp"

namespace ice {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "4.83 kN" or "312 N".
std::string force_text(double F) {
  if (!std::isfinite(F)) return "n/a";
  return std::abs(F) >= 1e3 ? fmt("%.3g kN", F / 1e3) : fmt("%.3g N", F);
}

std::string line_load_text(double q) { return std::isfinite(q) ? fmt("%.3g kN/m", q) : "no width"; }

// Fails before anything is read or written.
void check_outputs(const std::string& output, const std::string& plot) {
  { AtomicPath probe(output); }
  if (!plot.empty()) {
    AtomicPath probe(plot);
    check_plot_file(plot);
  }
}

void check_options(double resample, double lowpass, double contact_threshold) {
  if (resample < 0.0 || !std::isfinite(resample)) throw Error("--resample must be a positive length in metres");
  if (lowpass < 0.0 || !std::isfinite(lowpass)) throw Error("--lowpass must be a positive frequency in Hz");
  if (contact_threshold < 0.0) throw Error("--contact-threshold must be a force >= 0 N");
}

// The record that events, statistics and plots use: filtered (if asked),
// then resampled (if asked).
struct Processed {
  FLRecord raw, filtered, analysed;
  bool has_filtered = false;
};

Processed process(const std::string& run, const std::string& structure, double width, double lowpass_cutoff, double dL) {
  Processed p;
  p.raw = read_fl_record(run, structure, width);
  if (lowpass_cutoff > 0.0) {
    p.filtered = lowpass(p.raw, lowpass_cutoff);
    p.has_filtered = true;
  }
  const FLRecord& source = p.has_filtered ? p.filtered : p.raw;
  p.analysed = dL > 0.0 ? resample(source, dL) : source;
  return p;
}

}  // namespace

std::string output_stem(const std::string& csv_path) {
  return ends_with(csv_path, ".csv") ? csv_path.substr(0, csv_path.size() - 4) : csv_path;
}

std::string run_fl_job(const FLJob& job) {
  if (job.output.empty()) throw Error("no output file given (-o fl.csv)");
  check_options(job.resample, job.lowpass, job.contact_threshold);
  check_thresholds(job.thresholds);
  check_outputs(job.output, job.plot);  // before the (possibly long) read
  const ReferenceCurve reference = job.reference.empty() ? ReferenceCurve{} : read_reference_csv(job.reference);

  const Processed p = process(job.run, job.structure, job.width, job.lowpass, job.resample);
  const std::string stem = output_stem(job.output);
  std::vector<std::string> written;

  // fl.csv: on the L grid when resampled (raw samples then in fl.raw.csv).
  if (job.resample > 0.0) {
    const FLRecord raw_grid = resample(p.raw, job.resample);
    write_fl_csv(job.output, raw_grid, p.has_filtered ? &p.analysed : nullptr);
    written.push_back(job.output);
    write_fl_csv(stem + ".raw.csv", p.raw);
    written.push_back(stem + ".raw.csv");
  } else {
    write_fl_csv(job.output, p.raw, p.has_filtered ? &p.filtered : nullptr);
    written.push_back(job.output);
  }

  const std::vector<PeakEvent> events = find_peak_events(p.analysed, job.thresholds);
  const FLStatistics st = fl_statistics(p.analysed, events, job.contact_threshold);
  if (job.events) {
    write_events_csv(stem + ".events.csv", events);
    write_events_json(stem + ".events.json", p.analysed, events, job.thresholds);
    written.push_back(stem + ".events.csv");
    written.push_back(stem + ".events.json");
  }
  if (job.stats) {
    write_stats_json(stem + ".stats.json", p.analysed, st, job.run);
    written.push_back(stem + ".stats.json");
  }
  if (!job.plot.empty()) {
    PlotOptions opt;
    opt.title = !job.title.empty() ? job.title : p.raw.source + ": F on '" + p.analysed.structure + "'";
    opt.reference = job.reference.empty() ? nullptr : &reference;
    opt.background = p.has_filtered ? &p.raw : nullptr;
    plot_fl(job.plot, p.analysed, events, opt);
    written.push_back(job.plot);
  }

  std::ostringstream out;
  out << job.run << ": structure '" << p.analysed.structure << "' (w = " << p.analysed.width << " m), "
      << p.raw.size() << " load samples, t = " << fmt("%.4g", p.raw.time.front()) << " .. "
      << fmt("%.4g", p.raw.time.back()) << " s, L = " << fmt("%.4g", p.raw.pushed_length.front()) << " .. "
      << fmt("%.4g", p.raw.pushed_length.back()) << " m\n";
  if (!p.raw.run_status.empty() && p.raw.run_status != "complete")  // "" for a CSV record
    out << "  note: the run's status is '" << p.raw.run_status
        << "' (still running, interrupted or failed): the record ends at its last flush\n";
  if (p.has_filtered || job.resample > 0.0) {
    out << "  analysed:";
    if (p.has_filtered) out << " low-pass " << job.lowpass << " Hz";
    if (job.resample > 0.0) out << " resampled every " << job.resample << " m (" << p.analysed.size() << " points)";
    out << "\n";
  }
  if (job.stats) {
    out << "  max F " << force_text(st.max_force) << " (" << line_load_text(st.max_line_load) << ") at L = "
        << fmt("%.4g", st.max_force_length) << " m; mean F " << force_text(st.mean_force) << " ("
        << line_load_text(st.mean_line_load) << ")\n";
    out << "  " << st.event_count << " peak events";
    if (st.peak_trend_valid)
      out << ", peak trend " << fmt("%+.3g", st.peak_trend_slope) << " N/m ("
          << (st.peak_trend_sign > 0 ? "increasing" : st.peak_trend_sign < 0 ? "decreasing" : "flat") << ")";
    out << "; in contact " << fmt("%.1f", 100.0 * st.contact_fraction) << " % of the samples\n";
    if (std::isfinite(st.weight_correlation))
      out << "  correlation of F with the supported ice weight r = " << fmt("%.3f", st.weight_correlation) << "\n";
    if (std::isfinite(st.max_ride_up_height))
      out << "  ride-up up to " << fmt("%.3g", st.max_ride_up_height) << " m above the water (at L = "
          << fmt("%.4g", st.max_ride_up_length) << " m)\n";
  } else if (job.events) {
    out << "  " << events.size() << " peak events\n";
  }
  out << "  wrote";
  for (const auto& w : written) out << ' ' << w;
  out << "\n";
  return out.str();
}

std::string run_envelope_job(const EnvelopeJob& job) {
  if (job.runs.empty()) throw Error("envelope needs at least one run file");
  if (job.output.empty()) throw Error("no output file given (-o envelope.csv)");
  check_options(job.resample, job.lowpass, job.contact_threshold);
  check_thresholds(job.thresholds);
  check_outputs(job.output, job.plot);
  const ReferenceCurve reference = job.reference.empty() ? ReferenceCurve{} : read_reference_csv(job.reference);

  std::vector<FLRecord> records;
  std::vector<FLStatistics> stats;
  for (const std::string& run : job.runs) {
    const Processed p = process(run, job.structure, job.width, job.lowpass, 0.0);
    stats.push_back(fl_statistics(p.analysed, find_peak_events(p.analysed, job.thresholds), job.contact_threshold));
    records.push_back(p.analysed);
  }
  const Envelope env = fl_envelope(records, job.resample);
  const std::string stem = output_stem(job.output);
  write_envelope_csv(job.output, env);

  // Per-run table, and the ensemble means of each run's maximum and mean.
  std::ostringstream table;
  table << "run,structure,samples,L_end_m,max_F_N,mean_F_N,max_line_load_kN_per_m,mean_line_load_kN_per_m,events\n";
  std::ostringstream out;
  out << "envelope of " << records.size() << " runs on L = " << fmt("%.4g", env.length.front()) << " .. "
      << fmt("%.4g", env.length.back()) << " m every " << fmt("%.4g", env.dL) << " m\n";
  out << "  run                                  max F      mean F     max q      mean q     events\n";
  double sum_max = 0.0, sum_mean = 0.0, sum_qmax = 0.0, sum_qmean = 0.0;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const FLStatistics& s = stats[r];
    auto csv = [](double v) { return std::isfinite(v) ? fmt("%.10g", v) : std::string("NaN"); };
    table << job.runs[r] << ',' << records[r].structure << ',' << s.samples << ',' << csv(s.length_end) << ','
          << csv(s.max_force) << ',' << csv(s.mean_force) << ',' << csv(s.max_line_load) << ','
          << csv(s.mean_line_load) << ',' << s.event_count << '\n';
    char line[256];
    std::snprintf(line, sizeof line, "  %-34s %-10s %-10s %-10s %-10s %zu\n", job.runs[r].c_str(),
                  force_text(s.max_force).c_str(), force_text(s.mean_force).c_str(),
                  line_load_text(s.max_line_load).c_str(), line_load_text(s.mean_line_load).c_str(), s.event_count);
    out << line;
    sum_max += s.max_force, sum_mean += s.mean_force, sum_qmax += s.max_line_load, sum_qmean += s.mean_line_load;
  }
  const double n = static_cast<double>(records.size());
  out << "  ensemble mean of each run's max F " << force_text(sum_max / n) << " (" << line_load_text(sum_qmax / n)
      << "), of each run's mean F " << force_text(sum_mean / n) << " (" << line_load_text(sum_qmean / n) << ")\n";
  {
    AtomicPath path(stem + ".runs.csv");
    std::FILE* f = std::fopen(path.temporary().c_str(), "w");
    if (!f) throw Error("cannot write '" + path.target() + "'");
    const std::string text = table.str();
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !ok) throw Error("error while writing '" + path.target() + "'");
    path.commit();
  }
  std::vector<std::string> written = {job.output, stem + ".runs.csv"};
  if (!job.plot.empty()) {
    PlotOptions opt;
    opt.title = !job.title.empty() ? job.title
                                   : "F-L envelope of " + std::to_string(records.size()) + " runs, structure '" +
                                         records[0].structure + "'";
    opt.reference = job.reference.empty() ? nullptr : &reference;
    plot_envelope(job.plot, env, records[0].width, opt);
    written.push_back(job.plot);
  }
  out << "  wrote";
  for (const auto& w : written) out << ' ' << w;
  out << "\n";
  return out.str();
}

}  // namespace ice
