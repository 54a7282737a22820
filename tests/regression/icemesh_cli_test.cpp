// icemesh as a user runs it: a mesh and its report, and bad input that
// must give one error line, a non-zero exit and no file at all.
#include <catch2/catch.hpp>

#include <regex>

#include "regression/cli_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ice/mesh.hpp"

namespace fs = std::filesystem;

namespace {

using Result = ice::test::CommandResult;
Result run(const std::string& args) { return ice::test::run_tool("icemesh", args); }

struct Dir : ice::test::TempDir {
  Dir() : TempDir("icemesh_cli_") {}
};

int lines(const std::string& s) { return ice::test::count_lines(s); }

}  // namespace

TEST_CASE("icemesh rect writes a mesh and info reports it", "[icemesh]") {
  Dir d;
  const Result r = run("rect --width 1 --length 3 --thickness 0.05 --elements 300 --seed 4 --tag 'end:x>2.8' -o " +
                       d / "m.h5");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(d / "m.h5"));
  CHECK(fs::exists(d / "m.xdmf"));
  const ice::SheetMesh m = ice::read_mesh(d / "m.h5");
  CHECK(m.cell_count() == 300);
  CHECK(m.seed == 4);
  CHECK(m.regions.at("end") == ice::select_cells(m, "x>2.8"));
  const Result i = run("info " + d / "m.h5");
  CHECK(i.status == 0);
  CHECK(i.output.find("elements         300") != std::string::npos);
  CHECK(i.output.find("region           end: " + std::to_string(m.regions.at("end").size()) + " cells") !=
        std::string::npos);
}

TEST_CASE("icemesh bad input: one error line, non-zero exit, nothing written", "[icemesh]") {
  Dir d;
  std::ofstream(d / "bowtie.csv") << "0,0\n1,1\n1,0\n0,1\n";
  const std::string out = " -o " + d / "bad.h5";
  const char* cases[] = {
      "rect --width 0 --length 3 --thickness 0.05 --elements 30",
      "rect --width 1 --length -3 --thickness 0.05 --elements 30",
      "rect --width 1 --length 3 --thickness 0.05 --elements 1",
      "rect --width 1 --length 3 --thickness 0.05 --element-size -0.1",
      "rect --width 1 --length 3 --thickness 1.5 --elements 30",
      "rect --width 1 --length 3 --elements 30",  // no thickness
      "rect --width 1 --length 3 --thickness 0.05 --elements 30 --tag 'end:z>1'",
      "rect --width 1 --length 3 --thickness 0.05 --elements 30 --element-size 0.1",
      "polygon BOWTIE --thickness 0.05 --elements 30",
      "ring --inner-radius 2 --outer-radius 1 --thickness 0.05 --elements 30",
  };
  for (std::string c : cases) {
    const auto k = c.find("BOWTIE");
    if (k != std::string::npos) c.replace(k, 6, d / "bowtie.csv");
    const Result r = run(c + out);
    INFO(c << "\n" << r.output);
    CHECK(r.status != 0);
    CHECK(lines(r.output) == 1);
    CHECK(r.output.rfind("icemesh: error: ", 0) == 0);
  }
  const Result r = run("rect --width 1 --length 3 --thickness 0.05 --elements 30 -o " + d / "no/such/dir/m.h5");
  CHECK(r.status != 0);
  CHECK(r.output.find("does not exist") != std::string::npos);
  const Result i = run("info " + d / "bowtie.csv");
  CHECK(i.status != 0);
  CHECK(lines(i.output) == 1);
  // Nothing but the input file is left in the folder.
  int files = 0;
  for (const auto& e : fs::directory_iterator(d.path)) files += e.path().filename() != "bowtie.csv";
  CHECK(files == 0);
}

TEST_CASE("icemesh --help explains the subcommands", "[icemesh]") {
  const Result r = run("--help");
  CHECK(r.status == 0);
  for (const char* s : {"rect", "polygon", "disc", "ring", "info", "--thickness", "[m]"})
    CHECK((r.output.find(s) != std::string::npos || run("rect --help").output.find(s) != std::string::npos));
}

TEST_CASE("every tool's --version names the code version and the commit it was built from", "[icemesh][icesim][icefl][icerender]") {
  // The commit is what ensemble provenance records: 40 hex digits, "+changes"
  // when built from a modified tree, or "unknown" outside a git checkout.
  const std::regex line(R"(^(icemesh|icesim|icefl|icerender) ice-fdem [0-9.]+, commit ([0-9a-f]{40}(\+changes)?|unknown)\n$)");
  for (const char* tool : {"icemesh", "icesim", "icefl", "icerender"}) {
    CAPTURE(tool);
    const auto r = ice::test::run_tool(tool, "--version");
    CHECK(r.status == 0);
    CHECK(std::regex_match(r.output, line));
    CHECK(r.output.rfind(tool, 0) == 0);
  }
}
