// The runnable verification cases (cases/verify/*.json) run through icesim
// as a user runs them, checked against the closed forms their descriptions
// state.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cli_support.hpp"
#include "ice/util/h5.hpp"

using namespace ice;
using namespace ice::test;

TEST_CASE("cases/verify/fracture_pull.json: one face opens and dissipates G_f b h", "[regression][icesim]") {
  TempDir dir("verify_fracture_pull_");
  const std::string case_path = std::string(ICE_SOURCE_DIR) + "/cases/verify/fracture_pull.json";
  const CommandResult r = run_tool("icesim", "'" + case_path + "' -o '" + dir / "run.h5" + "' --threads 1");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const h5::File f = h5::File::open_read(dir / "run.h5");
  const double fracture = f.read<double>("/energy/fracture").back();
  const double expected = 18.0 * 0.1 * 0.045;  // G_f x the 0.1 m x 0.045 m face
  CHECK(std::abs(fracture / expected - 1.0) < 0.02);
  CHECK(f.read<std::int64_t>("/loads/broken_beams").back() == 2);  // both failed, in series
  std::vector<hsize_t> dims;
  const std::vector<float> damage = f.read<float>("/frames/beam_damage", &dims);
  REQUIRE(dims.size() == 2);
  REQUIRE(dims[1] == 2);
  const float last_a = damage[damage.size() - 2], last_b = damage.back();
  CHECK(std::max(last_a, last_b) == 1.0f);  // one opened fully
  CHECK(std::min(last_a, last_b) < 0.2f);   // the other unloaded early
  const double residual = f.read<double>("/energy/residual").back();
  CHECK(std::abs(residual) < 0.01 * f.read<double>("/energy/driven_work").back());
}
