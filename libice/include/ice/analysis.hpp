// Analysis of the load on a structure: the F-L record (horizontal ice load F
// against the length of ice pushed L), resampling, a low-pass filter, peak
// load events, statistics and ensemble envelopes (paper's Figures 3 and 4).
// Used by icefl; every function works on in-memory records so it can be
// tested on synthetic signals. SI units: s, m, N.
//
// Sign convention (ice/types.hpp: the sheet is pushed in -x onto a structure
// at its x = 0 end): /loads/force is the contact force ON the structure, so
// the ice pushes it in -x and down. The record stores the loads positive in
// that sense:
//   horizontal F = -force_x  (> 0 when the ice pushes the structure in -x)
//   vertical   V = -force_z  (> 0 when the ice presses the structure down)
//   lateral      = +force_y
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ice/types.hpp"

namespace ice {

struct LoadRecord;

// Proposed run-file dataset [S x ns] f64: weight of the ice resting on each
// structure at each load sample [N]. read_fl_record reads it when present.
inline constexpr const char* supported_weight_dataset = "/loads/supported_weight";
// Run-file dataset [S x ns] f64: ride-up height of the ice on each structure
// [m] (ride_up_height in ice/contact.hpp); read when present.
inline constexpr const char* ride_up_dataset = "/loads/ride_up_height";

struct FLRecord {
  std::string structure;                 // structure name
  std::string source;                    // the run's case name, or a CSV record's file stem (plot titles)
  std::string run_status;                // the run file's status (complete, running, ...); "" if not from a file
  double width = 0.0;                    // structure width for line loads [m]
  std::vector<double> time;              // [s]
  std::vector<double> pushed_length;     // L [m]
  std::vector<double> horizontal;        // F [N], see the sign convention above
  std::vector<double> vertical;          // V [N]
  std::vector<double> lateral;           // [N]
  // Weight of the ice resting on the structure [N], when the run stores it
  // in supported_weight_dataset (older runs do not: empty, and the
  // correlation is then not reported).
  std::vector<double> supported_weight;
  // Ride-up height [m] of the ice touching the structure, when stored
  // (ride_up_dataset); empty otherwise.
  std::vector<double> ride_up_height;
  std::size_t size() const { return time.size(); }
};

// One structure's record from the load samples (structure = index).
FLRecord fl_record(const LoadRecord& loads, int structure, const std::string& name, double width);
// Reads a run file through RunReader. structure: a name from the run's
// structure list, or "" for the first structure. Throws ice::Error (one line)
// when the file is not a readable icesim run, has no structures or no load
// samples, or the name is unknown.
// A CSV record written by icefl (columns time_s, L_m, F_N, V_N, Fy_N and,
// when present, W_N and rideup_m; other columns ignored) is read as well:
// it has no structure width, so `width` [m] must be given for it.
FLRecord read_fl_record(const std::string& run_path, const std::string& structure = "", double width = 0.0);

// Piecewise-linear interpolation of y(x) at xq; x non-decreasing; xq outside
// [x.front(), x.back()] is clamped to the end values. Where x repeats (the
// sheet stood still) the sample that comes last wins.
std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& xq);

// The record on the grid L_k = k dL covering [L_first, L_last] (k integer,
// first and last grid points inside the record), every channel linearly
// interpolated in L. Throws ice::Error if dL <= 0 or L decreases.
FLRecord resample(const FLRecord& record, double dL);

// Zero-phase low-pass filter: a second-order Butterworth section (bilinear
// transform, cutoff pre-warped) run forward and then backward (filtfilt), so
// peaks are not shifted in time. The combined response is |H(f)|^2 of the
// Butterworth: gain 1 at f = 0, exactly 1/2 at the cutoff, falling as
// (cutoff/f)^4 above it. Ends are padded by odd reflection (3 periods of the
// cutoff, at most n-1 samples) and the filter starts at steady state, so a
// constant or a straight line passes unchanged; within about 3/cutoff
// seconds of an end whose value is off the local mean, the reflection leaves
// a decaying offset (as in any filtfilt). Samples must be uniform in
// time (relative spread of the step < 1e-6) and 0 < cutoff < sample_rate/2;
// otherwise ice::Error.
std::vector<double> lowpass(const std::vector<double>& signal, double sample_rate, double cutoff);
// Filters F, V, lateral of a record (uniform in time) with cutoff [Hz].
FLRecord lowpass(const FLRecord& record, double cutoff);

// Peak load event: a rise, a maximum and an abrupt drop.
//  - candidate peak: a local maximum of F (F[i] > F[i-1], F[i] >= F[i+1]);
//  - peak F must be >= max(min_peak_force, min_peak_fraction * max F);
//  - drop: F must fall to the drop level (1 - min_drop_ratio) F_peak within
//    max_drop_time after the peak, before it exceeds the peak again;
//  - end: the lowest F (first one if tied) from that crossing until F climbs
//    back above the drop level (the next rise) or max_drop_time has passed;
//    drop_ratio = (F_peak - F_end) / F_peak >= min_drop_ratio;
//  - start: the lowest F between the previous event's end (or the record
//    start) and the peak (last one if tied), where the rise begins;
//  - candidates up to the previous event's end belong to that event.
// A peak whose drop is not in the record (the run ended) is not an event.
struct EventThresholds {
  double min_peak_fraction = 0.1;  // of the record's maximum F [-]
  double min_peak_force = 0.0;     // [N]
  double min_drop_ratio = 0.3;     // [-]
  double max_drop_time = 5.0;      // [s]
};

struct PeakEvent {
  std::size_t start = 0, peak = 0, end = 0;  // sample indices in the record
  double start_time = 0, start_length = 0, start_force = 0;
  double peak_time = 0, peak_length = 0, peak_force = 0;
  double end_time = 0, end_length = 0, end_force = 0;
  double drop_ratio = 0;  // (peak_force - end_force) / peak_force
};

std::vector<PeakEvent> find_peak_events(const FLRecord& record, const EventThresholds& thresholds = {});
// Throws ice::Error naming the option when a threshold is out of range.
void check_thresholds(const EventThresholds& thresholds);

struct LinearFit {
  double slope = 0.0, intercept = 0.0;
  bool valid = false;  // false with fewer than 2 points or all x equal
};
LinearFit least_squares_line(const std::vector<double>& x, const std::vector<double>& y);
// Pearson correlation coefficient; NaN if fewer than 2 points or a constant series.
double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y);

struct FLStatistics {
  std::size_t samples = 0;
  double duration = 0.0;                       // last - first time [s]
  double length_start = 0.0, length_end = 0.0;  // L range [m]
  double max_force = 0.0;                      // max F [N]
  double max_force_time = 0.0, max_force_length = 0.0;
  double mean_force = 0.0;                     // arithmetic mean of F over all samples [N]
  double mean_force_in_contact = 0.0;          // over the samples in contact [N]
  double max_line_load = 0.0, mean_line_load = 0.0;  // F / width [kN/m]
  double max_vertical = 0.0, mean_vertical = 0.0;    // [N]
  std::size_t event_count = 0;
  // Trend of the events' peak F with their peak L: least-squares slope [N/m]
  // and its sign (+1, -1; 0 when there are fewer than 2 events).
  double peak_trend_slope = 0.0, peak_trend_intercept = 0.0;
  int peak_trend_sign = 0;
  bool peak_trend_valid = false;
  // Fraction of samples with |(F, V, lateral)| > contact_threshold.
  double contact_fraction = 0.0;
  // Pearson correlation of F with the supported ice weight; NaN if not stored.
  double weight_correlation = 0.0;
  // Largest ride-up height [m] and its L [m]; NaN if not stored.
  double max_ride_up_height = 0.0, max_ride_up_length = 0.0;
};

// Statistics of a record whose samples are uniform in time (as icesim writes
// them) or in L (resampled at constant drive speed). Throws on an empty record.
FLStatistics fl_statistics(const FLRecord& record, const std::vector<PeakEvent>& events,
                           double contact_threshold = 0.0);

// Envelope of an ensemble on the common grid L_k = k dL over the union of the
// runs' L ranges: at each grid point, min/max/mean of F over the runs whose
// record covers that L (linear interpolation), and how many did.
// dL <= 0: the smallest median sample spacing in L among the runs.
struct Envelope {
  double dL = 0.0;
  std::vector<double> length, min, max, mean;
  std::vector<int> runs;
};
Envelope fl_envelope(const std::vector<FLRecord>& records, double dL = 0.0);

// A reference curve (experiment): L [m], F [N].
struct ReferenceCurve {
  std::string label;
  std::vector<double> length, force;
};
// CSV or whitespace-separated; '#' comments, blank lines and one leading
// header line are skipped; the first two columns are L [m] and F [N].
ReferenceCurve read_reference_csv(const std::string& path);

// Output files, each written atomically (ice::AtomicPath).
// fl.csv columns: time_s, L_m, F_N, V_N, Fy_N (and the filtered
// F_lowpass_N, V_lowpass_N when `filtered` is given, same rows).
void write_fl_csv(const std::string& path, const FLRecord& record, const FLRecord* filtered = nullptr);
// events.csv: one row per event (index, start/peak/end time, L, F, drop ratio).
void write_events_csv(const std::string& path, const std::vector<PeakEvent>& events);
// events.json: {"structure", "thresholds", "events": [...]}.
void write_events_json(const std::string& path, const FLRecord& record, const std::vector<PeakEvent>& events,
                       const EventThresholds& thresholds);
// stats.json: every FLStatistics field (NaN as null) plus provenance.
void write_stats_json(const std::string& path, const FLRecord& record, const FLStatistics& stats,
                      const std::string& source);
void write_envelope_csv(const std::string& path, const Envelope& envelope);

// Plots through gnuplot (a subprocess running a generated script). The
// format follows the file name: .png (pngcairo), .svg, or .pdf (pdfcairo,
// 160 x 90 mm with 8 pt text, for print). Throws ice::Error if
// gnuplot is missing or fails.
struct PlotOptions {
  std::string title;
  const ReferenceCurve* reference = nullptr;
  const FLRecord* background = nullptr;  // e.g. the unfiltered record, drawn faint behind
};
void plot_fl(const std::string& path, const FLRecord& record, const std::vector<PeakEvent>& events,
             const PlotOptions& options = {});
void plot_envelope(const std::string& path, const Envelope& envelope, double width,
                   const PlotOptions& options = {});
// Throws ice::Error unless the plot file's name gives a format the plots
// know (before anything is written).
void check_plot_file(const std::string& path);

// What icefl does, as library calls (the app only parses arguments).
struct FLJob {
  std::string run;                // run.h5
  std::string output;             // fl.csv; the other outputs are named from its stem
  std::string structure;          // "" = the run's first structure
  bool stats = false, events = false;
  std::string plot;               // "" or fl.png / fl.svg
  std::string reference;          // "" or a reference CSV (L [m], F [N])
  double resample = 0.0;          // dL [m]; 0 = keep the load samples
  double lowpass = 0.0;           // cutoff [Hz]; 0 = off
  double contact_threshold = 0.0; // [N]
  double width = 0.0;             // structure width [m] of a CSV record (run files hold theirs)
  std::string title;              // plot title; "" = the run's case name and the structure
  EventThresholds thresholds;
};
// Output names from the CSV path: fl.csv -> fl.stats.json, fl.events.csv,
// fl.events.json, fl.raw.csv (the unfiltered load samples, when resampled).
std::string output_stem(const std::string& csv_path);
// Runs the job, writes every output atomically and returns a short
// human-readable summary (several lines). Throws ice::Error.
std::string run_fl_job(const FLJob& job);

struct EnvelopeJob {
  std::vector<std::string> runs;
  std::string output;     // envelope.csv; the per-run table goes to <stem>.runs.csv
  std::string structure;
  std::string plot, reference;
  double resample = 0.0;  // dL [m]; 0 = the finest median spacing among the runs
  double lowpass = 0.0;   // [Hz], applied to every run before the envelope
  double contact_threshold = 0.0;
  double width = 0.0;     // structure width [m] of CSV records
  std::string title;      // plot title; "" = the number of runs and the structure
  EventThresholds thresholds;
};
std::string run_envelope_job(const EnvelopeJob& job);

}  // namespace ice
