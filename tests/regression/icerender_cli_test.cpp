// icerender from the command line: what -o names (one PNG image, a folder
// of frames, or a refused picture format), decided before the run is read;
// print sizes; the inset's record from another file; the interaction camera
// as the default for peak events; and
// icesim -q, which makes its run, says nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli_support.hpp"
#include "icerender/image.hpp"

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

  // Print size: 120 x 80 mm at 300 dpi is 1417 x 945 px, and the PNG says 300 dpi.
  const CommandResult print = run_tool("icerender", d / "run.h5" + " -o " + d / "fig.png" +
                                                        " --size 120x80mm --dpi 300 --font-size 8 -q");
  INFO(print.output);
  REQUIRE(print.status == 0);
  const ice::render::Image fig = ice::render::read_png((d / "fig.png"));
  CHECK(fig.width == 1417);
  CHECK(fig.height == 945);
  {
    std::ifstream in(d / "fig.png", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = bytes.find("pHYs");
    REQUIRE(at != std::string::npos);
    const auto b = [&](size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 4 + i])); };
    CHECK(((b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3)) == 11811u);  // pixels per metre: 300 / 0.0254
  }
  for (const char* bad : {" --size 120x80", " --size 120x80mm --width 800", " --size 120x80mm --dpi 5",
                          " --font-size 200"}) {
    CAPTURE(bad);
    const CommandResult r = run_tool("icerender", d / "run.h5" + " -o " + d / "bad.png" + bad);
    CHECK(r.status == 1);
    CHECK(count_lines(r.output) == 1);
    CHECK_FALSE(fs::exists(d.path / "bad.png"));
  }

  // --inset-record: icefl's CSV record is drawn in the inset (and named in
  // the image's spec); a file that is not a record is one error line, no image.
  REQUIRE(run_tool("icefl", d / "run.h5" + " -o " + d / "record.csv").status == 0);
  const CommandResult with_record = run_tool("icerender", d / "run.h5" + " -o " + d / "inset.png" + " --inset-record " +
                                                              d / "record.csv" + " -q");
  INFO(with_record.output);
  CHECK(with_record.status == 0);
  {
    std::ifstream in(d.path / "inset.json");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("\"inset\": true") != std::string::npos);
    CHECK(text.find("inset record " + (d.path / "record.csv").string()) != std::string::npos);
  }
  std::ofstream(d / "not_a_record.csv") << "a,b\n1,2\n";
  const CommandResult bad_record = run_tool("icerender", d / "run.h5" + " -o " + d / "bad_inset.png" +
                                                             " --inset-record " + d / "not_a_record.csv");
  CHECK(bad_record.status == 1);
  CHECK(count_lines(bad_record.output) == 1);
  CHECK(bad_record.output.find("not_a_record.csv") != std::string::npos);
  CHECK_FALSE(fs::exists(d.path / "bad_inset.png"));

  // A sequence of peak events is drawn with the interaction camera unless told otherwise.
  std::ofstream(d / "events.json") << R"({"events": [{"start_time": 0.0, "peak_time": 0.005, "end_time": 0.01}]})";
  const CommandResult ev = run_tool("icerender", d / "run.h5" + " -o " + d / "events" + " --events " +
                                                     d / "events.json" + " --before 0 --after 0 -q");
  INFO(ev.output);
  REQUIRE(ev.status == 0);
  std::ifstream spec_in(d.path / "events" / "render.json");
  const std::string spec((std::istreambuf_iterator<char>(spec_in)), std::istreambuf_iterator<char>());
  CHECK(spec.find("\"camera\": \"interaction\"") != std::string::npos);
  const CommandResult side = run_tool("icerender", d / "run.h5" + " -o " + d / "events_side" + " --events " +
                                                       d / "events.json" + " --camera side -q");
  CHECK(side.status == 0);
  std::ifstream side_in(d.path / "events_side" / "render.json");
  const std::string side_spec((std::istreambuf_iterator<char>(side_in)), std::istreambuf_iterator<char>());
  CHECK(side_spec.find("\"preset\": \"side\"") != std::string::npos);
}
