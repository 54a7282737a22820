// CSV and JSON outputs of icefl, each written to a temporary and renamed.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ice/analysis.hpp"
#include "ice/util/atomic_file.hpp"

namespace ice {

namespace {

// A text file written to the AtomicPath temporary and committed on close.
class AtomicText {
 public:
  explicit AtomicText(const std::string& path) : atomic_(path), out_(atomic_.temporary()) {
    if (!out_) throw Error("cannot write '" + path + "'");
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) throw Error("error while writing '" + atomic_.target() + "'");
    atomic_.commit();
  }

 private:
  AtomicPath atomic_;
  std::ofstream out_;
};

// %.10g: ten significant digits, far below the scatter of any load record.
std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json event_json(std::size_t k, const PeakEvent& e) {
  // Units in the file's "units" object; icerender reads start/peak/end.time.
  return {{"index", k},
          {"start", {{"sample", e.start}, {"time", e.start_time}, {"L", e.start_length}, {"F", e.start_force}}},
          {"peak", {{"sample", e.peak}, {"time", e.peak_time}, {"L", e.peak_length}, {"F", e.peak_force}}},
          {"end", {{"sample", e.end}, {"time", e.end_time}, {"L", e.end_length}, {"F", e.end_force}}},
          {"drop_ratio", e.drop_ratio}};
}

}  // namespace

void write_fl_csv(const std::string& path, const FLRecord& r, const FLRecord* filtered) {
  if (filtered && filtered->size() != r.size()) throw Error("internal: filtered record has a different length");
  AtomicText file(path);
  auto& o = file.stream();
  o << "time_s,L_m,F_N,V_N,Fy_N";
  if (filtered) o << ",F_lowpass_N,V_lowpass_N";
  const bool weight = r.supported_weight.size() == r.size(), ride_up = r.ride_up_height.size() == r.size();
  if (weight) o << ",W_N";
  if (ride_up) o << ",rideup_m";
  o << '\n';
  for (std::size_t i = 0; i < r.size(); ++i) {
    o << num(r.time[i]) << ',' << num(r.pushed_length[i]) << ',' << num(r.horizontal[i]) << ','
      << num(r.vertical[i]) << ',' << num(r.lateral[i]);
    if (filtered) o << ',' << num(filtered->horizontal[i]) << ',' << num(filtered->vertical[i]);
    if (weight) o << ',' << num(r.supported_weight[i]);
    if (ride_up) o << ',' << num(r.ride_up_height[i]);
    o << '\n';
  }
  file.commit();
}

void write_events_csv(const std::string& path, const std::vector<PeakEvent>& events) {
  AtomicText file(path);
  auto& o = file.stream();
  o << "event,start_sample,peak_sample,end_sample,start_time_s,peak_time_s,end_time_s,"
       "start_L_m,peak_L_m,end_L_m,start_F_N,peak_F_N,end_F_N,drop_ratio\n";
  for (std::size_t k = 0; k < events.size(); ++k) {
    const PeakEvent& e = events[k];
    o << k << ',' << e.start << ',' << e.peak << ',' << e.end << ',' << num(e.start_time) << ','
      << num(e.peak_time) << ',' << num(e.end_time) << ',' << num(e.start_length) << ',' << num(e.peak_length)
      << ',' << num(e.end_length) << ',' << num(e.start_force) << ',' << num(e.peak_force) << ','
      << num(e.end_force) << ',' << num(e.drop_ratio) << '\n';
  }
  file.commit();
}

void write_events_json(const std::string& path, const FLRecord& r, const std::vector<PeakEvent>& events,
                       const EventThresholds& th) {
  nlohmann::json j;
  j["format"] = "ice-fdem-events";
  j["structure"] = r.structure;
  j["units"] = {{"time", "s"}, {"L", "m"}, {"F", "N"}};
  j["thresholds"] = {{"min_peak_fraction", th.min_peak_fraction},
                     {"min_peak_force_N", th.min_peak_force},
                     {"min_drop_ratio", th.min_drop_ratio},
                     {"max_drop_time_s", th.max_drop_time}};
  j["events"] = nlohmann::json::array();
  for (std::size_t k = 0; k < events.size(); ++k) j["events"].push_back(event_json(k, events[k]));
  AtomicText file(path);
  file.stream() << j.dump(2) << '\n';
  file.commit();
}

void write_stats_json(const std::string& path, const FLRecord& r, const FLStatistics& s, const std::string& source) {
  nlohmann::json j;
  j["format"] = "ice-fdem-fl-stats";
  j["source"] = source;
  j["run_status"] = r.run_status;
  j["structure"] = r.structure;
  j["structure_width_m"] = r.width;
  j["samples"] = s.samples;
  j["duration_s"] = s.duration;
  j["L_start_m"] = s.length_start;
  j["L_end_m"] = s.length_end;
  j["max_F_N"] = s.max_force;
  j["max_F_time_s"] = s.max_force_time;
  j["max_F_L_m"] = s.max_force_length;
  j["mean_F_N"] = s.mean_force;
  j["mean_F_in_contact_N"] = s.mean_force_in_contact;
  j["max_line_load_kN_per_m"] = finite_or_null(s.max_line_load);
  j["mean_line_load_kN_per_m"] = finite_or_null(s.mean_line_load);
  j["max_V_N"] = s.max_vertical;
  j["mean_V_N"] = s.mean_vertical;
  j["events"] = s.event_count;
  j["peak_trend_slope_N_per_m"] = finite_or_null(s.peak_trend_slope);
  j["peak_trend_intercept_N"] = finite_or_null(s.peak_trend_intercept);
  j["peak_trend_sign"] = s.peak_trend_sign;
  j["contact_fraction"] = s.contact_fraction;
  j["weight_correlation"] = finite_or_null(s.weight_correlation);
  j["max_ride_up_height_m"] = finite_or_null(s.max_ride_up_height);
  j["max_ride_up_L_m"] = finite_or_null(s.max_ride_up_length);
  AtomicText file(path);
  file.stream() << j.dump(2) << '\n';
  file.commit();
}

void write_envelope_csv(const std::string& path, const Envelope& env) {
  AtomicText file(path);
  auto& o = file.stream();
  o << "L_m,F_min_N,F_max_N,F_mean_N,runs\n";
  for (std::size_t k = 0; k < env.length.size(); ++k) {
    const bool any = env.runs[k] > 0;
    o << num(env.length[k]) << ',' << (any ? num(env.min[k]) : "NaN") << ',' << (any ? num(env.max[k]) : "NaN")
      << ',' << (any ? num(env.mean[k]) : "NaN") << ',' << env.runs[k] << '\n';
  }
  file.commit();
}

ReferenceCurve read_reference_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read reference file '" + path + "'");
  ReferenceCurve ref;
  ref.label = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::string line;
  int number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    std::istringstream fields(line);
    std::string a, b;
    if (!(fields >> a)) continue;  // blank
    char* end_a = nullptr;
    char* end_b = nullptr;
    fields >> b;
    const double L = std::strtod(a.c_str(), &end_a);
    const double F = b.empty() ? 0.0 : std::strtod(b.c_str(), &end_b);
    const bool ok = !b.empty() && *end_a == '\0' && *end_b == '\0' && std::isfinite(L) && std::isfinite(F);
    if (!ok) {
      if (header_allowed) {
        header_allowed = false;
        continue;
      }
      throw Error("reference file '" + path + "' line " + std::to_string(number) +
                  ": expected two numbers, L [m] and F [N]");
    }
    header_allowed = false;
    ref.length.push_back(L);
    ref.force.push_back(F);
  }
  if (ref.length.empty()) throw Error("reference file '" + path + "' has no data rows (L [m], F [N])");
  return ref;
}

}  // namespace ice
