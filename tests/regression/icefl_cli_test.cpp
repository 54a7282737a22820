// icefl as a user runs it: the outputs of a run file and of an ensemble, and
// bad input that must give one error line, a non-zero exit and no file.
#include <catch2/catch.hpp>

#include "regression/cli_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"
#include "unit/io/tiny_model.hpp"

namespace fs = std::filesystem;

namespace {

using Result = ice::test::CommandResult;
Result icefl(const std::string& args) { return ice::test::run_tool("icefl", args); }

struct Dir : ice::test::TempDir {
  Dir() : TempDir("icefl_cli_") {}
};

int lines(const std::string& s) { return ice::test::count_lines(s); }

// A run file with a sawtooth load of three teeth (two complete events).
void write_run(const std::string& path, double offset) {
  using namespace ice;
  const Model m = test::tiny_model();
  RunWriter w(path, m, "{}");
  for (int i = 0; i < 123; ++i) {
    State s = test::tiny_state(m, 0);
    s.time = 0.1 * i;
    s.pushed_length = 0.05 * s.time;
    const double F = offset + 10.0 + (90.0 + 50.0 * (i / 41)) * (i % 41) / 40.0;
    s.structure_force = {Vec3(-F, 0.0, -0.5 * F)};
    w.write_sample(m, s);
  }
  w.set_status("complete");
  w.close();
}

void expect_one_error_line(const Result& r, int status, const std::string& fragment) {
  CAPTURE(r.output);
  CHECK(r.status == status);
  CHECK(lines(r.output) == 1);
  CHECK(r.output.rfind("icefl: error: ", 0) == 0);
  CHECK(r.output.find(fragment) != std::string::npos);
}

}  // namespace

TEST_CASE("icefl: help, a run's outputs, an ensemble envelope", "[regression][icefl]") {
  Dir d;
  const Result help = icefl("--help");
  CHECK(help.status == 0);
  CHECK(help.output.find("envelope") != std::string::npos);
  CHECK(help.output.find("[N]") != std::string::npos);
  CHECK(help.output.find("[m]") != std::string::npos);

  write_run(d / "a.h5", 0.0);
  write_run(d / "b.h5", 30.0);
  const Result r = icefl(d / "a.h5" + " -o " + d / "fl.csv" + " --stats --events --plot " + d / "fl.png");
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("2 peak events") != std::string::npos);
  for (const char* f : {"fl.csv", "fl.stats.json", "fl.events.csv", "fl.events.json", "fl.png"})
    CHECK(fs::file_size(d / f) > 0);

  const Result e = icefl("envelope " + d / "a.h5" + " " + d / "b.h5" + " -o " + d / "env.csv" + " --plot " +
                         d / "env.svg");
  CAPTURE(e.output);
  REQUIRE(e.status == 0);
  std::ifstream env(d / "env.csv");
  std::string header, first;
  std::getline(env, header);
  std::getline(env, first);
  CHECK(header == "L_m,F_min_N,F_max_N,F_mean_N,runs");
  CHECK(first == "0,10,40,25,2");  // L = 0: F = 10 N and 40 N
  CHECK(fs::file_size(d / "env.runs.csv") > 0);
  CHECK(fs::file_size(d / "env.svg") > 0);

  // .pdf: a vector PDF (pdfcairo) of 160 x 90 mm, i.e. 453 x 255 pt.
  const Result p = icefl(d / "a.h5" + " -o " + d / "fl2.csv" + " --plot " + d / "fl.pdf");
  CAPTURE(p.output);
  REQUIRE(p.status == 0);
  std::ifstream pdf_file(d / "fl.pdf", std::ios::binary);
  const std::string pdf((std::istreambuf_iterator<char>(pdf_file)), std::istreambuf_iterator<char>());
  CHECK(pdf.rfind("%PDF-", 0) == 0);
  CHECK(pdf.find("/MediaBox [ 0 0 453 255 ]") != std::string::npos);
}

TEST_CASE("icefl: bad input is one error line, a non-zero exit and no output", "[regression][icefl]") {
  Dir d;
  const std::string out = " -o " + d / "fl.csv" + " --stats --events";
  std::ofstream(d / "text.h5") << "not HDF5\n";
  expect_one_error_line(icefl(d / "text.h5" + out), 1, "not a readable HDF5 file");
  expect_one_error_line(icefl(d / "missing.h5" + out), 1, "missing.h5");
  {
    ice::h5::File f = ice::h5::File::create(d / "foreign.h5");
    f.write("/x", std::vector<double>{1, 2});
  }
  expect_one_error_line(icefl(d / "foreign.h5" + out), 1, "not an icesim run file");
  write_run(d / "good.h5", 0.0);
  {
    std::ifstream in(d / "good.h5", std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    std::ofstream(d / "cut.h5", std::ios::binary) << bytes.str().substr(0, bytes.str().size() / 2);
  }
  expect_one_error_line(icefl(d / "cut.h5" + out), 1, "cut.h5");
  expect_one_error_line(icefl(d / "good.h5" + out + " --structure cone"), 1, "no structure 'cone'");
  expect_one_error_line(icefl(d / "good.h5" + " -o " + d / "no/such/folder/fl.csv"), 1, "does not exist");
  expect_one_error_line(icefl(d / "good.h5" + out + " --plot " + d / "fl.gif"), 1, ".png, .svg or .pdf");
  expect_one_error_line(icefl(d / "good.h5" + out + " --resample -1"), 2, "--resample");
  expect_one_error_line(icefl(d / "good.h5" + out + " --no-such-option"), 2, "--no-such-option");
  expect_one_error_line(icefl(d / "good.h5"), 1, "no output file");
  // Event thresholds are checked before anything is written.
  expect_one_error_line(icefl(d / "good.h5" + out + " --drop-ratio 2"), 1, "--drop-ratio");
  expect_one_error_line(icefl(d / "good.h5" + out + " --min-peak-fraction -0.5"), 1, "--min-peak-fraction");
  expect_one_error_line(icefl(d / "good.h5" + out + " --drop-time 0"), 1, "--drop-time");
  expect_one_error_line(icefl("envelope " + d / "good.h5" + " -o " + d / "env.csv --drop-ratio 0"), 1, "--drop-ratio");
  CHECK(d.files() == 4);  // the four input files only
}
