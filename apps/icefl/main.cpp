// icefl: the F-L record of an icesim run (horizontal ice load F against the
// length of ice pushed L), its peak-load events, statistics and plots, and
// the envelope of an ensemble of runs. Argument parsing only; the work is in
// libice/src/analysis.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "ice/analysis.hpp"
#include "ice/version.hpp"

namespace {

void add_common(CLI::App& app, std::string& structure, double& width, std::string& plot, std::string& title,
                std::string& reference, double& resample, double& lowpass, double& contact, ice::EventThresholds& th) {
  app.add_option("--structure", structure, "Structure to analyse, by name (default: the run's first structure)");
  app.add_option("--width", width, "Structure width for line loads [m] (default: the run file's); needed for a CSV record (an fl.csv written by icefl) as input")
      ->check(CLI::PositiveNumber);
  app.add_option("--plot", plot, "Plot file, .png, .svg or .pdf (160 x 90 mm, 8 pt text, for print; needs gnuplot)");
  app.add_option("--title", title, "Plot title (default: the run's case name and the structure)");
  app.add_option("--reference", reference,
                 "Reference curve to overlay, e.g. an experiment: CSV with columns L [m], F [N]");
  app.add_option("--resample", resample, "Resample on a fixed L grid with this step dL [m] (default: off)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--lowpass", lowpass,
                 "Zero-phase 2nd-order Butterworth low-pass on F and V with this cutoff [Hz] (default: off)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--contact-threshold", contact, "Samples with |force| above this count as in contact [N]")->capture_default_str();
  app.add_option("--min-peak-fraction", th.min_peak_fraction,
                 "Event peaks must reach this fraction of the record's maximum F [-]")->capture_default_str();
  app.add_option("--min-peak", th.min_peak_force, "Event peaks must reach this force [N]")->capture_default_str();
  app.add_option("--drop-ratio", th.min_drop_ratio,
                 "An event's drop (F_peak - F_end) / F_peak must reach this [-]")->capture_default_str();
  app.add_option("--drop-time", th.max_drop_time, "The drop must happen within this time after the peak [s]")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "icefl: F-L records of icesim runs. F is the horizontal ice load on the structure [N] (positive when the ice\n"
      "pushes it in -x), L the length of ice pushed [m]. Peak-load events are a rise, a maximum and an abrupt drop.\n"
      "\n"
      "  icefl run.h5 -o fl.csv --stats --events --plot fl.png\n"
      "  icefl envelope run1.h5 run2.h5 ... -o envelope.csv --plot envelope.png\n"
      "\n"
      "Outputs (from the stem of -o): fl.csv, fl.stats.json, fl.events.csv, fl.events.json, fl.raw.csv (with\n"
      "--resample); envelope.csv and envelope.runs.csv. Every file is written to a temporary and renamed.",
      "icefl"};
  app.set_help_flag("-h,--help", "Print this help and exit");

  ice::FLJob job;
  app.add_option("run", job.run, "icesim run file (run.h5), or an F-L record CSV written by icefl (with --width)");
  app.add_option("-o,--output", job.output, "F-L record CSV: time_s, L_m, F_N, V_N, Fy_N");
  app.add_flag("--stats", job.stats, "Write <stem>.stats.json and print a summary");
  app.add_flag("--events", job.events, "Write the peak-load events to <stem>.events.csv and <stem>.events.json");
  add_common(app, job.structure, job.width, job.plot, job.title, job.reference, job.resample, job.lowpass,
             job.contact_threshold, job.thresholds);

  ice::EnvelopeJob env;
  CLI::App* envelope = app.add_subcommand(
      "envelope", "Min/max/mean envelope of F over several runs on a common L grid (paper's Figure 3), plus a table "
                  "of each run's max and mean F (<stem>.runs.csv)");
  envelope->add_option("runs", env.runs, "icesim run files")->required();
  envelope->add_option("-o,--output", env.output, "Envelope CSV: L_m, F_min_N, F_max_N, F_mean_N, runs")->required();
  add_common(*envelope, env.structure, env.width, env.plot, env.title, env.reference, env.resample, env.lowpass,
             env.contact_threshold, env.thresholds);

  app.set_version_flag("--version", std::string("icefl ") + ice::code_version() + ", commit " + ice::code_commit());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "icefl: error: " << e.what() << " (see icefl --help)\n";
    return 2;
  }

  try {
    if (*envelope) {
      std::cout << ice::run_envelope_job(env);
    } else {
      if (job.run.empty()) throw ice::Error("no run file given (icefl run.h5 -o fl.csv; see --help)");
      if (job.output.empty()) throw ice::Error("no output file given (-o fl.csv)");
      std::cout << ice::run_fl_job(job);
    }
  } catch (const std::exception& e) {
    std::cerr << "icefl: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
