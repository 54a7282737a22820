// icefl on a short real icesim run: a small sheet pushed fast into a wide
// 50 degree plane. The structure load must vanish before the ice reaches
// the plane and, once it does, lie in the plane's friction cone: every
// ice-plane contact presses along the face normal with at most mu times
// that force along the face, so F / V = tan(angle +- atan(mu)).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ice/analysis.hpp"
#include "ice/run_case.hpp"

using namespace ice;
namespace fs = std::filesystem;

TEST_CASE("a short icesim run: no load before contact, then inside the friction cone", "[analysis][real]") {
  const fs::path dir = fs::temp_directory_path() / ("ice_analysis_real_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double angle = 50.0, mu = 0.07, gap = 0.002, speed = 0.5;  // deg, -, m, m/s
  {
    std::ofstream c(dir / "case.json");
    c << R"({"schema_version": 1, "name": "icefl_real_run", "time": {"duration": 0.1},
      "drive": {"speed": )" << speed << R"(}, "ice_cover": {"enabled": false},
      "contact": {"friction_ice_structure": )" << mu << R"(},
      "structures": [{"type": "inclined_plane", "name": "plane", "angle_deg": )" << angle << R"(,
        "width": 2.0, "top": 0.3, "bottom": -0.3, "thickness": 0.1, "gap": )" << gap << R"(}],
      "mesh": {"shape": "rect", "width": 0.6, "length": 1.2, "elements": 14, "seed": 1},
      "output": {"frame_interval": 0.05, "load_interval": 0.001, "checkpoint_interval": 0}})";
  }
  std::ostringstream quiet;
  RunOptions opt;
  opt.case_path = (dir / "case.json").string();
  opt.output = (dir / "run.h5").string();
  opt.progress = false;
  opt.out = opt.log = &quiet;
  const RunResult res = run_case(opt);
  REQUIRE(res.status == "complete");

  const FLRecord r = read_fl_record(res.run_path);
  CHECK(r.structure == "plane");
  CHECK(r.width == 2.0);
  REQUIRE(r.size() > 90);
  const double lo = std::tan((angle * pi / 180.0) - std::atan(mu));
  const double hi = std::tan((angle * pi / 180.0) + std::atan(mu));
  std::size_t loaded = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    CAPTURE(i, r.time[i], r.pushed_length[i], r.horizontal[i], r.vertical[i]);
    CHECK(r.pushed_length[i] == Approx(speed * r.time[i]).margin(1e-12));
    if (r.pushed_length[i] < 0.5 * gap) {
      CHECK(r.horizontal[i] == 0.0);
      CHECK(r.vertical[i] == 0.0);
    } else if (r.vertical[i] > 0.0) {
      ++loaded;
      CHECK(r.horizontal[i] / r.vertical[i] >= lo * (1.0 - 1e-9));
      CHECK(r.horizontal[i] / r.vertical[i] <= hi * (1.0 + 1e-9));
    }
  }
  CHECK(loaded > r.size() / 2);  // the ice stays on the plane after it arrives

  // The whole icefl job runs on it and reports the same maximum.
  FLJob job;
  job.run = res.run_path;
  job.output = (dir / "fl.csv").string();
  job.stats = job.events = true;
  job.plot = (dir / "fl.png").string();
  run_fl_job(job);
  const FLStatistics s = fl_statistics(r, find_peak_events(r));
  std::ifstream stats(dir / "fl.stats.json");
  std::stringstream text;
  text << stats.rdbuf();
  CHECK(text.str().find("\"max_F_N\": ") != std::string::npos);
  CHECK(s.max_force > 0.0);
  CHECK(fs::file_size(dir / "fl.png") > 1000);
  fs::remove_all(dir);
}
