// icerender from the command line: what -o names (one PNG image, a folder
// of frames, or a refused picture format), decided before the run is read;
// and icesim -q, which makes its run, says nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "cli_support.hpp"

using namespace ice::test;
namespace fs = std::filesystem;

TEST_CASE("icerender -o: FILE.png in any case is one image, other formats are refused, a folder is a sequence",
          "[regression][icerender]") {
  TempDir d("icerender_cli_");
  std::ofstream(d / "case.json") << R"({"time": {"duration": 0.01}, "structures": [{"type": "inclined_plane"}],
    "mesh": {"shape": "rect", "width": 1.0, "length": 2.0, "elements": 12, "seed": 1},
    "output": {"frame_interval": 0.005}})";
  const CommandResult sim = run_tool("icesim", d / "case.json" + " -o " + d / "run.h5" + " -q");
  REQUIRE(sim.status == 0);
  CHECK(sim.output.empty());  // -q: no progress and no summary

  const CommandResult upper = run_tool("icerender", d / "run.h5" + " -o " + d / "Fig.PNG" + " -q");
  INFO(upper.output);
  CHECK(upper.status == 0);
  CHECK(fs::is_regular_file(d.path / "Fig.PNG"));

  for (const char* name : {"fig.jpg", "fig.JPEG", "fig.pdf", "fig.svg"}) {
    CAPTURE(name);
    const CommandResult r = run_tool("icerender", d / "run.h5" + " -o " + d / name + " -q");
    CHECK(r.status == 1);
    CHECK(count_lines(r.output) == 1);
    CHECK(r.output.find("writes PNG images") != std::string::npos);
    CHECK_FALSE(fs::exists(d.path / name));
  }
  // Refused before the run is read: a missing run does not matter.
  const CommandResult early = run_tool("icerender", d / "missing.h5" + " -o " + d / "fig.jpg");
  CHECK(early.output.find("writes PNG images") != std::string::npos);

  // A damaged run (its last three quarters overwritten) is one error line and no folder.
  fs::copy_file(d.path / "run.h5", d.path / "damaged.h5");
  {
    std::fstream f(d / "damaged.h5", std::ios::in | std::ios::out | std::ios::binary);
    const auto size = fs::file_size(d.path / "damaged.h5");
    f.seekp(static_cast<std::streamoff>(size / 4));
    const std::string zeros(static_cast<std::size_t>(size - size / 4), '\0');
    f.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
  }
  const CommandResult damaged = run_tool("icerender", d / "damaged.h5" + " -o " + d / "damaged_frames" + " -q");
  INFO(damaged.output);
  CHECK(damaged.status == 1);
  CHECK(count_lines(damaged.output) == 1);
  CHECK_FALSE(fs::exists(d.path / "damaged_frames"));

  const CommandResult seq = run_tool("icerender", d / "run.h5" + " -o " + d / "frames" + " -q");
  INFO(seq.output);
  CHECK(seq.status == 0);
  CHECK(fs::is_regular_file(d.path / "frames" / "frame_00000.png"));
}
