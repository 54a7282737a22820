// icefl on run files written by RunWriter: reading, the sign convention, the
// outputs of a whole job, and bad input (foreign, empty, truncated files).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ice/analysis.hpp"
#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"
#include "icerender/sequence.hpp"
#include "unit/io/tiny_model.hpp"

using namespace ice;
namespace fs = std::filesystem;

namespace {

// A fresh folder per test case for the outputs.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("ice_analysis_test_" + std::to_string(getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
  std::size_t files() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

// Horizontal load F(i) of a sawtooth: teeth of 40 samples rising from 10 N
// to 100 + 50 k N, dropping to 10 N; load samples every 0.1 s at 0.05 m/s.
double sawtooth_force(int i, double offset) {
  const int k = i / 41, j = i % 41;
  return offset + 10.0 + (90.0 + 50.0 * k) * j / 40.0;
}

void write_run(const std::string& path, int samples, double offset = 0.0, double speed = 0.05) {
  const Model m = test::tiny_model();
  RunWriter w(path, m, "{}");
  for (int i = 0; i < samples; ++i) {
    State s = test::tiny_state(m, 0);
    s.time = 0.1 * i;
    s.pushed_length = speed * s.time;
    const double F = sawtooth_force(i, offset);
    s.structure_force = {Vec3(-F, 3.0, -0.5 * F)};  // force on the structure: -x, down
    w.write_sample(m, s);
  }
  w.set_status("complete");
  w.close();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t lines(const std::string& path) {
  const std::string s = slurp(path);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("read_fl_record: the structure load of a run file, positive into the structure", "[analysis][run]") {
  TempDir dir("read");
  write_run(dir / "run.h5", 164);  // four teeth
  const FLRecord r = read_fl_record(dir / "run.h5");
  CHECK(r.structure == "plane");
  CHECK(r.width == 4.6);
  REQUIRE(r.size() == 164);
  for (int i = 0; i < 164; ++i) {
    CHECK(r.horizontal[i] == sawtooth_force(i, 0.0));
    CHECK(r.vertical[i] == 0.5 * sawtooth_force(i, 0.0));
    CHECK(r.lateral[i] == 3.0);
    CHECK(r.pushed_length[i] == 0.05 * (0.1 * i));
  }
  const auto ev = find_peak_events(r);
  REQUIRE(ev.size() == 3);  // the fourth tooth has no drop before the end
  for (int k = 0; k < 3; ++k) {
    CHECK(ev[k].peak == 41u * k + 40);
    CHECK(ev[k].peak_force == 100.0 + 50.0 * k);
  }
  CHECK(read_fl_record(dir / "run.h5", "plane").size() == 164);
  CHECK_THROWS_WITH(read_fl_record(dir / "run.h5", "cone"), Catch::Contains("no structure 'cone'") &&
                                                                   Catch::Contains("plane"));
}

TEST_CASE("icefl job: CSV, statistics, events and plots", "[analysis][run]") {
  TempDir dir("job");
  write_run(dir / "run.h5", 164);
  FLJob job;
  job.run = dir / "run.h5";
  job.output = dir / "fl.csv";
  job.stats = job.events = true;
  job.plot = dir / "fl.png";
  const std::string summary = run_fl_job(job);
  CHECK(summary.find("3 peak events") != std::string::npos);
  CHECK(lines(dir / "fl.csv") == 165);
  // The run stores the supported weight and the ride-up as well.
  CHECK(slurp(dir / "fl.csv").rfind("time_s,L_m,F_N,V_N,Fy_N,W_N,rideup_m\n0,0,10,5,3,", 0) == 0);
  CHECK(lines(dir / "fl.events.csv") == 4);
  const auto stats = nlohmann::json::parse(slurp(dir / "fl.stats.json"));
  CHECK(stats["max_F_N"].get<double>() == 250.0);
  CHECK(stats["max_line_load_kN_per_m"].get<double>() == Approx(0.25 / 4.6).epsilon(1e-14));
  CHECK(stats["events"].get<int>() == 3);
  CHECK(stats["peak_trend_sign"].get<int>() == 1);
  CHECK(stats["contact_fraction"].get<double>() == 1.0);
  CHECK(stats["weight_correlation"].is_null());
  CHECK(stats["run_status"] == "complete");
  CHECK(summary.find("note:") == std::string::npos);
  const auto events = nlohmann::json::parse(slurp(dir / "fl.events.json"));
  REQUIRE(events["events"].size() == 3);
  CHECK(events["events"][2]["peak"]["F"].get<double>() == 200.0);
  CHECK(events["events"][2]["peak"]["time"].get<double>() == Approx(0.1 * (41 * 2 + 40)).epsilon(1e-14));
  CHECK(events["units"]["F"] == "N");
  CHECK(events["events"][2]["end"]["sample"].get<int>() == 41 * 2 + 41);
  // icerender reads both events files to the same times.
  for (const char* name : {"fl.events.json", "fl.events.csv"}) {
    CAPTURE(name);
    const auto times = render::read_events(dir / name);
    REQUIRE(times.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(times[k].peak == Approx(events["events"][k]["peak"]["time"].get<double>()).epsilon(1e-9));
      CHECK(times[k].end == Approx(events["events"][k]["end"]["time"].get<double>()).epsilon(1e-9));
      CHECK(times[k].start == Approx(events["events"][k]["start"]["time"].get<double>()).epsilon(1e-9));
    }
  }
  const std::string png = slurp(dir / "fl.png");
  CHECK(png.rfind("\x89PNG", 0) == 0);

  // SVG, resampled and filtered: fl.csv on the grid, raw samples beside it.
  job.plot = dir / "fl.svg";
  job.resample = 0.01;
  job.lowpass = 1.0;
  run_fl_job(job);
  const std::string svg = slurp(dir / "fl.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  // Title from the run (its case has no name: the file's stem) and the line
  // load in kN/m whatever unit F is drawn in (N here).
  CHECK(svg.find(">run: F on 'plane'<") != std::string::npos);
  CHECK(svg.find("line load [kN/m]") != std::string::npos);
  CHECK(svg.find("horizontal ice load [N]") != std::string::npos);
  CHECK(lines(dir / "fl.csv") == 1 + 82);  // L = 0 .. 0.815 m every 0.01 m
  CHECK(slurp(dir / "fl.csv").rfind("time_s,L_m,F_N,V_N,Fy_N,F_lowpass_N,V_lowpass_N,W_N,rideup_m\n", 0) == 0);
  CHECK(lines(dir / "fl.raw.csv") == 165);
  for (const auto& e : fs::directory_iterator(dir.path))
    CHECK(e.path().string().find(".partial") == std::string::npos);
}

TEST_CASE("icefl reads its own CSV record back: the same statistics and events as from the run file", "[analysis][run]") {
  TempDir dir("csv_record");
  write_run(dir / "run.h5", 164);
  FLJob job;
  job.run = dir / "run.h5";
  job.output = dir / "fl.csv";
  job.stats = job.events = true;
  job.lowpass = 1.0;
  run_fl_job(job);
  FLJob again = job;
  again.run = dir / "fl.csv";
  again.output = dir / "again.csv";
  // A CSV record has no structure width.
  CHECK_THROWS_WITH(run_fl_job(again), Catch::Contains("give --width"));
  again.width = 4.6;
  run_fl_job(again);
  const auto a = nlohmann::json::parse(slurp(dir / "fl.stats.json")), b = nlohmann::json::parse(slurp(dir / "again.stats.json"));
  for (const char* key : {"max_F_N", "mean_F_N", "max_line_load_kN_per_m", "events", "max_ride_up_height_m"}) {
    CAPTURE(key);
    CHECK(a[key].get<double>() == Approx(b[key].get<double>()).epsilon(1e-9));  // the CSV keeps 10 digits
  }
  CHECK(slurp(dir / "fl.events.csv") == slurp(dir / "again.events.csv"));
  // The columns it needs, and numbers in them.
  std::ofstream(dir / "bad.csv") << "time_s,L_m,F_N\n0,0,1\n";
  again.run = dir / "bad.csv";
  CHECK_THROWS_WITH(run_fl_job(again), Catch::Contains("has no column 'V_N'"));
  std::ofstream(dir / "bad.csv") << "time_s,L_m,F_N,V_N,Fy_N\n0,0,1,2,3\n0.1,0.005,x,2,3\n";
  CHECK_THROWS_WITH(run_fl_job(again), Catch::Contains("line 3: 'x' is not a number"));
}

TEST_CASE("icefl envelope job over shifted runs", "[analysis][run]") {
  TempDir dir("envelope");
  EnvelopeJob job;
  for (int k = 0; k < 3; ++k) {
    const std::string run = dir / ("run" + std::to_string(k) + ".h5");
    write_run(run, 123, 20.0 * k);
    job.runs.push_back(run);
  }
  job.output = dir / "envelope.csv";
  job.plot = dir / "envelope.png";
  job.resample = 0.005;  // the sample spacing in L: grid points fall on the samples
  run_envelope_job(job);
  std::ifstream in(dir / "envelope.csv");
  std::string line;
  std::getline(in, line);
  CHECK(line == "L_m,F_min_N,F_max_N,F_mean_N,runs");
  int row = 0;
  while (std::getline(in, line)) {
    double L, lo, hi, mean;
    int runs;
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%d", &L, &lo, &hi, &mean, &runs) == 5);
    CHECK(runs == 3);
    CHECK(lo == Approx(sawtooth_force(row, 0.0)).epsilon(1e-9));
    CHECK(hi == Approx(sawtooth_force(row, 40.0)).epsilon(1e-9));
    CHECK(mean == Approx(sawtooth_force(row, 20.0)).epsilon(1e-9));
    ++row;
  }
  CHECK(row == 123);
  CHECK(lines(dir / "envelope.runs.csv") == 4);
  CHECK(slurp(dir / "envelope.png").rfind("\x89PNG", 0) == 0);
}

TEST_CASE("icefl: foreign, empty and truncated files are one clear error and leave no output", "[analysis][run]") {
  TempDir dir("bad");
  FLJob job;
  job.output = dir / "fl.csv";
  job.stats = job.events = true;

  std::ofstream(dir / "text.h5") << "not HDF5\n";
  job.run = dir / "text.h5";
  CHECK_THROWS_WITH(run_fl_job(job), Catch::Contains("not a readable HDF5 file"));

  {
    h5::File f = h5::File::create(dir / "foreign.h5");
    f.write("/x", std::vector<double>{1, 2});
  }
  job.run = dir / "foreign.h5";
  CHECK_THROWS_WITH(run_fl_job(job), Catch::Contains("not an icesim run file"));

  write_run(dir / "empty.h5", 0);
  job.run = dir / "empty.h5";
  CHECK_THROWS_WITH(run_fl_job(job), Catch::Contains("no load samples"));

  write_run(dir / "good.h5", 2000);
  const auto size = fs::file_size(dir / "good.h5");
  {
    const std::string bytes = slurp(dir / "good.h5");
    std::ofstream(dir / "cut.h5", std::ios::binary) << bytes.substr(0, size / 2);
  }
  job.run = dir / "cut.h5";
  try {
    run_fl_job(job);
    FAIL("a truncated run file was read without an error");
  } catch (const Error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("cut.h5") != std::string::npos);
    CHECK(msg.find('\n') == std::string::npos);
  }
  // Nothing written for any of the bad inputs: only the five input files.
  CHECK(dir.files() == 5);
  CHECK_FALSE(fs::exists(dir / "fl.csv"));

  // A bad reference file is reported before the run is read.
  std::ofstream(dir / "ref.csv") << "L,F\n0,1\n0.5,zz\n";
  job.run = dir / "good.h5";
  job.reference = dir / "ref.csv";
  CHECK_THROWS_WITH(run_fl_job(job), Catch::Contains("ref.csv' line 3"));
  job.reference.clear();
  job.plot = dir / "fl.jpg";
  CHECK_THROWS_WITH(run_fl_job(job), Catch::Contains("must end in .png, .svg or .pdf"));
  CHECK(dir.files() == 6);  // the five inputs and ref.csv: still nothing written
}

TEST_CASE("the supported ice weight is read when the run stores it and correlated with F", "[analysis][run]") {
  TempDir dir("weight");
  write_run(dir / "run.h5", 100);
  CHECK(read_fl_record(dir / "run.h5").supported_weight.size() == 100);  // icesim writes it
  {
    // A run from before icesim recorded the weight: no weight, no correlation.
    h5::File f = h5::File::open_write(dir / "run.h5");
    REQUIRE(H5Ldelete(f.id(), supported_weight_dataset, H5P_DEFAULT) >= 0);
  }
  CHECK(read_fl_record(dir / "run.h5").supported_weight.empty());
  {
    h5::File f = h5::File::open_write(dir / "run.h5");
    std::vector<double> w;
    for (int i = 0; i < 100; ++i) w.push_back(2.0 * sawtooth_force(i, 0.0) + 5.0);  // one structure
    f.write(supported_weight_dataset, w, {100, 1});
  }
  const FLRecord r = read_fl_record(dir / "run.h5");
  REQUIRE(r.supported_weight.size() == 100);
  CHECK(r.supported_weight[41] == 25.0);
  CHECK(fl_statistics(r, {}).weight_correlation == Approx(1.0).epsilon(1e-12));
}
