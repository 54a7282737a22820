// icesim end to end through ice::run_case: a short driven run against a
// plane, its run file, interruption, and resume bit for bit.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "cli_support.hpp"
#include "ice/checkpoint.hpp"
#include "ice/run_case.hpp"
#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"

using namespace ice;
namespace fs = std::filesystem;

namespace {

// A small, fast case: 1 x 2 m sheet of 24 elements, pushed at 0.5 m/s onto a
// 50 degree plane 2 mm in front of it, so contact starts within a few steps.
const char* const small_case = R"({
  "name": "regression",
  "time": {"duration": 0.2},
  "drive": {"speed": 0.5},
  "structures": [{"type": "inclined_plane", "gap": 0.002, "top": 0.3, "bottom": -0.3}],
  "mesh": {"shape": "rect", "width": 1.0, "length": 2.0, "elements": 24, "seed": 5},
  "output": {"frame_interval": 0.004, "load_interval": 0.001}
})";

// A fresh temporary folder per test (cli_support.hpp).
using Dir = test::TempDir;

RunOptions options(const Dir& d, const std::string& out, double until, std::ostringstream& sink) {
  const std::string case_path = d / "case.json";
  if (!fs::exists(case_path)) std::ofstream(case_path) << small_case;
  RunOptions o;
  o.case_path = case_path;
  o.output = d / out;
  o.until = until;
  o.progress = false;
  o.out = &sink;
  o.log = &sink;
  o.threads = 1;
  return o;
}

// Every dataset of a group, bit for bit.
void require_same_datasets(const std::string& a, const std::string& b, const std::vector<std::string>& sets) {
  h5::File fa = h5::File::open_read(a), fb = h5::File::open_read(b);
  for (const auto& s : sets) {
    INFO(s);
    REQUIRE(fa.exists(s) == fb.exists(s));
    if (!fa.exists(s)) continue;
    REQUIRE(fa.shape(s) == fb.shape(s));
    const auto va = fa.read<double>(s), vb = fb.read<double>(s);
    REQUIRE(va.size() == vb.size());
    size_t diff = 0;
    for (size_t i = 0; i < va.size(); ++i) diff += std::memcmp(&va[i], &vb[i], sizeof(double)) != 0;
    CHECK(diff == 0);
  }
}

const std::vector<std::string> state_sets = {
    "/state/time", "/state/step", "/state/position", "/state/orientation", "/state/velocity",
    "/state/angular_velocity", "/state/damage", "/state/cohesive", "/state/broken_beams", "/state/contact_pairs",
    "/state/contact_tangential_spring", "/state/contact_data", "/state/contact_touching", "/state/structure_force",
    "/state/structure_moment", "/state/pushed_length", "/state/energy/kinetic", "/state/energy/driven_work",
    "/state/energy/contact_plastic", "/state/energy/residual"};
const std::vector<std::string> run_sets = {"/frames/time",     "/frames/position",    "/frames/orientation",
                                           "/frames/velocity", "/frames/beam_damage", "/frames/vertex_position",
                                           "/loads/time",      "/loads/force",        "/loads/moment",
                                           "/energy/kinetic",  "/energy/driven_work", "/energy/residual"};

}  // namespace

TEST_CASE("icesim: a short driven run writes a complete, readable run file", "[regression][icesim]") {
  Dir d("icesim_regression_e2e_");
  std::ostringstream sink;
  const RunResult r = run_case(options(d, "run.h5", 0.02, sink));
  REQUIRE(r.status == "complete");
  CHECK(r.run_path == d / "run.h5");
  CHECK(fs::exists(d / "run.xdmf"));
  CHECK(fs::exists(d / "run.ckpt.h5"));
  CHECK(!fs::exists(d / "run.h5.partial"));
  const double dt = r.time_step.dt;
  CHECK(r.time_step.automatic);
  CHECK(dt == Approx(0.5 * r.time_step.limit).epsilon(1e-15));
  const std::int64_t steps = std::llround(0.02 / dt);
  CHECK(r.steps == steps);

  RunReader run(r.run_path);
  CHECK(run.status() == "complete");
  CHECK(run.body_count() == 25);  // 24 elements + the plane
  CHECK(run.structure_names() == std::vector<std::string>{"plane"});
  // Frames and samples on the step schedule, counting the initial state.
  const std::int64_t frame_every = std::max<std::int64_t>(1, std::llround(0.004 / dt));
  const std::int64_t sample_every = std::max<std::int64_t>(1, std::llround(0.001 / dt));
  CHECK(run.frame_count() == 1 + steps / frame_every);
  const LoadRecord loads = run.loads();
  CHECK(static_cast<std::int64_t>(loads.time.size()) == 1 + steps / sample_every);
  // The drive: L = v t exactly, and the driven bodies moved by -v t in x.
  for (size_t k = 0; k < loads.time.size(); ++k) CHECK(loads.pushed_length[k] == Approx(0.5 * loads.time[k]).margin(1e-12));
  const RunFrame last = run.frame(run.frame_count() - 1);
  const auto kinds = run.kinds();
  const auto x0 = run.initial_positions();
  for (int i = 0; i < run.body_count(); ++i)
    if (kinds[i] == BodyKind::driven) CHECK(last.position[i].x() - x0[i].x() == Approx(-0.5 * last.time).margin(1e-6));
  // Contact with the plane: it is pushed in -x by the ice by the end.
  CHECK(loads.force.back().at(0).x() < 0);
  // The resolved case is stored and parses to the same case.
  CHECK(parse_case(run.case_json()).resolved_json == run.case_json());
  CHECK_THAT(sink.str(), Catch::Contains("icesim: done"));
}

TEST_CASE("icesim: interrupted + resumed run is bit-identical to a straight run", "[regression][icesim]") {
  const std::vector<std::string> variant = GENERATE(
      std::vector<std::string>{}, std::vector<std::string>{"contact.enabled=false"},
      std::vector<std::string>{"contact.enabled=false", "beams.fracture=false"},
      std::vector<std::string>{"contact.enabled=false", "beams.fracture=false", "water.enabled=false"});
  INFO("variant " << (variant.empty() ? std::string("full") : variant.back()) << " " << variant.size());
  Dir d("icesim_regression_resume_");
  std::ostringstream sink;
  RunOptions o = options(d, "straight.h5", 0.03, sink);
  o.sets = variant;
  const RunResult straight = run_case(o);
  REQUIRE(straight.status == "complete");

  RunOptions first = options(d, "split.h5", 0.03, sink);
  first.sets = variant;
  first.interrupt_after_steps = straight.steps / 2 + 1;  // off the frame schedule on purpose
  const RunResult a = run_case(first);
  REQUIRE(a.status == "interrupted");
  CHECK(a.run_path == d / "split.h5.partial");
  CHECK(RunReader(a.run_path).status() == "interrupted");
  CHECK(!fs::exists(d / "split.h5"));

  RunOptions second = options(d, "split.h5", 0.03, sink);
  second.case_path.clear();
  second.resume = d / "split.ckpt.h5";
  const RunResult b = run_case(second);
  REQUIRE(b.status == "complete");
  CHECK(a.steps + b.steps == straight.steps);

  require_same_datasets(d / "straight.ckpt.h5", d / "split.ckpt.h5", state_sets);
  require_same_datasets(d / "straight.h5", d / "split.h5", run_sets);

  // Checkpointing after every step (a tiny wall-clock interval) does not change the results.
  RunOptions every = options(d, "every.h5", 0.03, sink);
  every.sets = variant;
  every.sets.push_back("output.checkpoint_interval=1e-9");
  REQUIRE(run_case(every).status == "complete");
  require_same_datasets(d / "straight.ckpt.h5", d / "every.ckpt.h5", state_sets);
  require_same_datasets(d / "straight.h5", d / "every.h5", run_sets);
  // And the resumed run can be extended further from its final checkpoint.
  RunOptions third = second;
  third.until = 0.035;
  const RunResult c = run_case(third);
  CHECK(c.status == "complete");
  CHECK(RunReader(d / "split.h5").frame_times().back() <= 0.035 + 1e-12);
}

TEST_CASE("icesim: a stopped run resumes after its folder is moved, copied or renamed", "[regression][icesim]") {
  Dir d("icesim_regression_portable_");
  std::ostringstream sink;
  const RunResult straight = run_case(options(d, "straight.h5", 0.03, sink));
  REQUIRE(straight.status == "complete");

  // A stopped run in its own folder.
  fs::create_directories(d / "a");
  RunOptions first = options(d, "a/run.h5", 0.03, sink);
  first.interrupt_after_steps = straight.steps / 2 + 1;
  REQUIRE(run_case(first).status == "interrupted");
  const auto resume_in = [&](const std::string& folder) {
    RunOptions o = options(d, "unused.h5", 0.03, sink);
    o.case_path.clear();
    o.output.clear();  // as icesim without -o: the run file beside the checkpoint
    o.resume = d / (folder + "/run.ckpt.h5");
    return run_case(o);
  };

  SECTION("moved") {
    fs::rename(d / "a", d / "moved");
    const RunResult r = resume_in("moved");
    REQUIRE(r.status == "complete");
    CHECK(r.run_path == (fs::path(d / "moved") / "run.h5").string());
    require_same_datasets(d / "straight.h5", d / "moved/run.h5", run_sets);
    require_same_datasets(d / "straight.ckpt.h5", d / "moved/run.ckpt.h5", state_sets);
    CHECK(!fs::exists(d / "a"));
  }
  SECTION("copied, and the original left as it was") {
    fs::copy(d / "a", d / "copy", fs::copy_options::recursive);
    const auto before = fs::last_write_time(d / "a/run.h5.partial");
    REQUIRE(resume_in("copy").status == "complete");
    require_same_datasets(d / "straight.h5", d / "copy/run.h5", run_sets);
    CHECK(fs::exists(d / "a/run.h5.partial"));
    CHECK(!fs::exists(d / "a/run.h5"));
    CHECK(fs::last_write_time(d / "a/run.h5.partial") == before);
    CHECK(RunReader(d / "a/run.h5.partial").status() == "interrupted");
  }
  SECTION("renamed run file and checkpoint are found by the checkpoint's own record, or refused") {
    fs::rename(d / "a", d / "b");
    fs::rename(d / "b/run.h5.partial", d / "b/other.h5.partial");
    // The checkpoint names run.h5.partial: without it a new run file starts.
    const RunResult r = resume_in("b");
    REQUIRE(r.status == "complete");
    CHECK_THAT(sink.str(), Catch::Contains("no run file beside checkpoint"));
    CHECK(fs::exists(d / "b/other.h5.partial"));
  }
  SECTION("a checkpoint copied alone starts a new run file where it lies, and its loads continue the straight run's") {
    fs::create_directories(d / "alone");
    fs::copy_file(d / "a/run.ckpt.h5", d / "alone/run.ckpt.h5");
    const auto before = fs::last_write_time(d / "a/run.h5.partial");
    REQUIRE(resume_in("alone").status == "complete");
    CHECK(fs::last_write_time(d / "a/run.h5.partial") == before);
    CHECK(!fs::exists(d / "a/run.h5"));
    // The segment's samples are the straight run's after the checkpoint, bit for bit.
    const LoadRecord all = RunReader(d / "straight.h5").loads(), segment = RunReader(d / "alone/run.h5").loads();
    const CheckpointInfo info = read_checkpoint_info(d / "a/run.ckpt.h5");
    REQUIRE(segment.time.size() + static_cast<size_t>(info.run_samples) == all.time.size());
    for (size_t k = 0; k < segment.time.size(); ++k) {
      const size_t j = k + static_cast<size_t>(info.run_samples);
      REQUIRE(std::memcmp(&segment.time[k], &all.time[j], sizeof(double)) == 0);
      for (size_t i = 0; i < all.force[j].size(); ++i)
        REQUIRE(std::memcmp(segment.force[k][i].data(), all.force[j][i].data(), 3 * sizeof(double)) == 0);
    }
    require_same_datasets(d / "straight.ckpt.h5", d / "alone/run.ckpt.h5", state_sets);
  }
  SECTION("a run file that is not the checkpoint's is refused and left alone") {
    // Another run of the same case, stopped later: same case, more samples.
    fs::create_directories(d / "mixed");
    RunOptions later = options(d, "mixed/run.h5", 0.03, sink);
    later.interrupt_after_steps = straight.steps / 2 + 40;
    REQUIRE(run_case(later).status == "interrupted");
    fs::copy_file(d / "a/run.ckpt.h5", d / "mixed/run.ckpt.h5", fs::copy_options::overwrite_existing);
    // A segment's file beside a checkpoint of the straight run: its loads
    // start late, so sample n is not the last before the checkpoint.
    fs::create_directories(d / "seg");
    fs::copy_file(d / "a/run.ckpt.h5", d / "seg/run.ckpt.h5");
    REQUIRE(resume_in("seg").status == "complete");
    fs::copy_file(d / "a/run.ckpt.h5", d / "seg/early.ckpt.h5");
    fs::rename(d / "seg/run.h5", d / "seg/run.h5.partial");
    std::string message;
    try {
      RunOptions o = options(d, "unused.h5", 0.03, sink);
      o.case_path.clear();
      o.output.clear();
      o.resume = d / "seg/early.ckpt.h5";
      run_case(o);
    } catch (const Error& e) {
      message = e.what();
    }
    CHECK_THAT(message, Catch::Contains("does not belong to checkpoint"));
    CHECK(RunReader(d / "seg/run.h5.partial").status() == "complete");
    // The later run's file has the checkpoint's counts and more, from the
    // same deterministic run: continuing it gives the straight run's bytes.
    REQUIRE(resume_in("mixed").status == "complete");
    require_same_datasets(d / "straight.h5", d / "mixed/run.h5", run_sets);
  }
}

// A small tmpfs mounted for one test (as root, as here and in CI), unmounted
// however the test ends; remount() changes its size in place.
struct TinyDisk {
  fs::path path;
  explicit TinyDisk(const std::string& size) : path(fs::temp_directory_path() / ("icesim_tiny_disk_" + std::to_string(getpid()))) {
    remove_stale();
    fs::create_directories(path);
    REQUIRE(geteuid() == 0);  // mounting a tmpfs needs root (the test suite runs as root here and in CI)
    REQUIRE(std::system(("mount -t tmpfs -o size=" + size + " tmpfs " + path.string()).c_str()) == 0);
  }
  void remount(const std::string& size) const {
    REQUIRE(std::system(("mount -o remount,size=" + size + " " + path.string()).c_str()) == 0);
  }
  ~TinyDisk() {
    (void)std::system(("umount " + path.string() + " 2>/dev/null").c_str());
    fs::remove_all(path);
  }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
  // The disks of test processes that were killed (a ctest timeout skips the
  // destructor): unmounted, so they do not pile up in /tmp.
  static void remove_stale() {
    const std::string prefix = "icesim_tiny_disk_";
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) != 0 || fs::exists("/proc/" + name.substr(prefix.size()))) continue;
      (void)std::system(("umount " + e.path().string() + " 2>/dev/null").c_str());
      std::error_code ignored;
      fs::remove_all(e.path(), ignored);
    }
  }
};

TEST_CASE("icesim: a full disk fails with the file and the cause, keeps what was flushed, and resumes once there is room",
          "[regression][icesim]") {
  // As a user meets it: the icesim tool (a failed HDF5 close leaves the file
  // open in the library until the process ends, so not run_case in this
  // process).
  Dir d("icesim_regression_disk_");
  std::ostringstream sink;
  const std::string sets = " --set output.checkpoint_interval=1e-9 --set output.flush_interval=1e-9 --threads 1";
  (void)options(d, "unused.h5", 0.3, sink);  // writes case.json
  REQUIRE(test::run_tool("icesim", d / "case.json" + " -o " + d / "straight.h5" + " --until 0.3 -q" + sets).status == 0);

  // The same run on a disk too small for it (it needs about 650 kB), at two
  // sizes: the run file's flush or the checkpoint's is the write that fails.
  const std::string size = GENERATE(std::string("300k"), std::string("450k"));
  CAPTURE(size);
  TinyDisk disk(size);
  const test::CommandResult full = test::run_tool("icesim", d / "case.json" + " -o " + disk / "run.h5" + " --until 0.3 -q" + sets);
  INFO(full.output);
  CHECK(full.status == 1);
  CHECK(test::count_lines(full.output) == 1);
  CHECK_THAT(full.output, Catch::Contains("No space left on device") && Catch::Contains(disk.path.string()) &&
                              Catch::Contains("icesim --resume " + disk / "run.ckpt.h5"));
  // What was flushed is readable and marked failed; the checkpoint is whole,
  // and no half-written one is left.
  {
    const RunReader partial(disk / "run.h5.partial");
    CHECK(partial.status() == "failed");
    CHECK(partial.sample_count() > 0);
    CHECK(read_checkpoint_info(disk / "run.ckpt.h5").run_samples > 0);
  }
  for (const auto& e : fs::directory_iterator(disk.path))
    CHECK(e.path().filename().string().find(".ckpt.h5.partial") == std::string::npos);

  // Room again: the run continues from its last checkpoint to the straight run's bytes.
  disk.remount("16m");
  const test::CommandResult resumed = test::run_tool("icesim", "--resume " + disk / "run.ckpt.h5" + " --until 0.3 -q --threads 1");
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  require_same_datasets(d / "straight.h5", disk / "run.h5", run_sets);
}

TEST_CASE("icesim: a resumed run's progress counts the whole run", "[regression][icesim]") {
  Dir d("icesim_regression_progress_");
  std::ostringstream sink;
  RunOptions first = options(d, "run.h5", 0.03, sink);
  RunOptions check = first;
  check.check = true;
  const std::int64_t total = std::llround(0.03 / run_case(check).time_step.dt);
  first.interrupt_after_steps = total / 2;
  REQUIRE(run_case(first).status == "interrupted");
  // Resumed at half way and stopped again after one step: the last
  // progress line says ~50 %, not this session's share.
  std::ostringstream log;
  RunOptions second = options(d, "run.h5", 0.03, sink);
  second.case_path.clear();
  second.resume = d / "run.ckpt.h5";
  second.progress = true;
  second.log = &log;
  second.interrupt_after_steps = 1;
  REQUIRE(run_case(second).status == "interrupted");
  const std::string text = log.str();
  INFO(text);
  const std::regex line("icesim: ([0-9]+)%");
  int percent = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it)
    percent = std::stoi((*it)[1]);
  CHECK(percent >= 45);
  CHECK(percent <= 55);

  // Run to the end: the last line says 100 %, however the steps' times round.
  std::ostringstream end_log;
  RunOptions third = options(d, "run.h5", 0.03, sink);
  third.case_path.clear();
  third.resume = d / "run.ckpt.h5";
  third.progress = true;
  third.log = &end_log;
  REQUIRE(run_case(third).status == "complete");
  const std::string end_text = end_log.str();
  INFO(end_text);
  for (auto it = std::sregex_iterator(end_text.begin(), end_text.end(), line); it != std::sregex_iterator(); ++it)
    percent = std::stoi((*it)[1]);
  CHECK(percent == 100);
}

// Whether process pid has a handler for SIGUSR1 (SigCgt in /proc/<pid>/status):
// run_case installs its stop handlers together, and Catch has none for it.
namespace {
bool catches_sigusr1(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGUSR1 - 1)) & 1;
  return false;
}
}  // namespace

TEST_CASE("icesim: SIGINT (or SIGUSR1, a scheduler's warning) finishes the step, marks the run interrupted and checkpoints",
          "[regression][icesim]") {
  const int sig = GENERATE(SIGINT, SIGUSR1);
  CAPTURE(sig);
  Dir d("icesim_regression_sigint_");
  std::ostringstream sink;
  RunOptions o = options(d, "run.h5", 1000.0, sink);  // would run for hours
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    try {
      const RunResult r = run_case(o);
      _exit(r.status == "interrupted" ? 42 : 1);
    } catch (...) {
      _exit(2);
    }
  }
  // Wait until the run is stepping (its stop handlers are installed, after
  // its run file is written), then interrupt. A signal before that would end
  // the child (Catch's handler, or none), which is not what is tested here.
  for (int k = 0; k < 600 && !catches_sigusr1(pid); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(fs::exists(d / "run.h5.partial"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 42);
  RunReader r(d / "run.h5.partial");
  CHECK(r.status() == "interrupted");
  const CheckpointInfo info = read_checkpoint_info(d / "run.ckpt.h5");
  CHECK(info.run_frames == r.frame_count());
  CHECK(info.run_samples == static_cast<std::int64_t>(r.loads().time.size()));
}

TEST_CASE("icesim: bad input gives one clear error and writes nothing", "[regression][icesim]") {
  Dir d("icesim_regression_bad_");
  std::ostringstream sink;
  {
    RunOptions o = options(d, "run.h5", 0.01, sink);
    o.sets = {"beams.poisson_ratio=0.5"};
    CHECK_THROWS_WITH(run_case(o), Catch::Contains("'beams.poisson_ratio'"));
  }
  {
    RunOptions o = options(d, "run.h5", 0.01, sink);
    o.sets = {"time.dt=1.0"};
    CHECK_THROWS_WITH(run_case(o), Catch::Contains("above the stable limit"));
  }
  {
    RunOptions o = options(d, "no_such_folder/run.h5", 0.01, sink);
    CHECK_THROWS_WITH(run_case(o), Catch::Contains("does not exist"));
  }
  for (const bool check : {false, true}) {
    // A sheet no machine here can hold is refused at once, with the estimate,
    // with and without --check (1e9 elements: about 12 TB).
    RunOptions o = options(d, "run.h5", 0.01, sink);
    o.sets = {"mesh.elements=1e9"};
    o.check = check;
    CHECK_THROWS_WITH(run_case(o), Catch::Contains("1e+09 elements needs about 12 TB of memory"));
  }
  CHECK(!fs::exists(d / "run.h5"));
  CHECK(!fs::exists(d / "run.h5.partial"));
  CHECK(!fs::exists(d / "run.ckpt.h5"));
  // --check prints the resolved case and the time step fraction, runs nothing.
  RunOptions o = options(d, "run.h5", 0.01, sink);
  o.check = true;
  std::ostringstream report;
  o.out = &report;
  CHECK(run_case(o).status == "checked");
  CHECK_THAT(report.str(), Catch::Contains("\"youngs_modulus\"") && Catch::Contains("of the limit") &&
                               Catch::Contains("ice elements      24"));
  CHECK(!fs::exists(d / "run.h5.partial"));
}
