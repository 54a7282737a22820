// The Makefile-driven validation report (cases/saarinen2000/Makefile) on a
// tiny configuration: two coarse runs for 0.3 s instead of nine for 330 s.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

using namespace ice::test;
namespace fs = std::filesystem;

namespace {

// make -f the validation Makefile with these variables (the caller's make
// flags dropped, so the test runs alike under ctest and make test).
CommandResult run_make(const std::string& vars, const std::string& mode = "") {
  return run_command("env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory " + mode + " -f " +
                     std::string(ICE_SOURCE_DIR) + "/cases/saarinen2000/Makefile " + vars);
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("make validation: runs, F-L records, pictures and the report; up to date after; a stopped run continues",
          "[regression][validation]") {
  TempDir dir("ice_validation_make_");
  const std::string bin = std::string(ICE_BINARY_DIR) + "/bin";
  const std::string vars = "OUT=" + dir.path.string() + " BIN=" + bin + " SIZES='60 80' SEEDS=1 UNTIL=0.3 THREADS=1";
  const CommandResult r = run_make(vars);
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* run : {"e60_s1", "e80_s1"})
    for (const char* f : {"run.h5", "fl.csv", "fl.stats.json", "fl_raw.stats.json", "fl.png", "max_load.png"})
      CHECK(fs::exists(dir.path / run / f));
  CHECK(fs::exists(dir.path / "envelope.png"));
  const std::string report = read(dir.path / "report.md");
  CHECK(report.find("| [e60_s1](e60_s1/fl.png) | 60 | 1 |") != std::string::npos);
  CHECK(report.find("| [e80_s1](e80_s1/fl.png) | 80 | 1 |") != std::string::npos);
  CHECK(report.find("Mean over the 2 runs of the maximum line load") != std::string::npos);
  CHECK(report.find("Not the whole case") != std::string::npos);  // 0.3 s of 330 s
  // Everything is up to date: make -q says so, and nothing runs again.
  CHECK(run_make(vars, "-q").status == 0);

  // A run stopped part way (its file still .partial, a checkpoint beside it)
  // is continued, not started again, and the report follows.
  const fs::path e80 = dir.path / "e80_s1";
  fs::rename(e80 / "run.h5", e80 / "run.h5.partial");
  const CommandResult again = run_make("OUT=" + dir.path.string() + " BIN=" + bin +
                                       " SIZES='60 80' SEEDS=1 UNTIL=0.4 THREADS=1");
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK(again.output.find("continuing e80_s1 from its checkpoint") != std::string::npos);
  CHECK(again.output.find("running e60_s1") == std::string::npos);  // finished: not run again
  const std::string stats = read(e80 / "fl.stats.json");
  const std::size_t at = stats.find("\"L_end_m\":");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(stats.substr(at + 10)) == Approx(0.4 * 0.05).margin(1e-9));  // L = drive speed x time
}

TEST_CASE("make validation: a missing tool fails, and no report is written", "[regression][validation]") {
  TempDir dir("ice_validation_bad_");
  const CommandResult r = run_make("OUT=" + dir.path.string() + " BIN=/nonexistent SIZES=60 SEEDS=1 UNTIL=0.1");
  CHECK(r.status != 0);
  CHECK_FALSE(fs::exists(dir.path / "report.md"));
  CHECK_FALSE(fs::exists(dir.path / "e60_s1" / "run.h5"));
}
