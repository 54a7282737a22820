// Case file: defaults, unknown keys with hints, range errors, --set.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "ice/case.hpp"

using namespace ice;
using nlohmann::json;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_case(text, sets, ".", "test.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("case: an empty case resolves to the documented defaults", "[io][case]") {
  const Case c = parse_case("{}");
  CHECK(c.ice_density == 930.0);
  CHECK(c.ice_thickness == 0.045);
  CHECK(c.gravity == 9.81);
  CHECK(c.beams.youngs_modulus == 70e6);
  CHECK(c.beams.poisson_ratio == 0.3);
  CHECK(c.beams.damping_ratio == 0.75);
  CHECK(c.beams.tensile_strength == 40e3);
  CHECK(c.beams.shear_strength == 40e3);
  CHECK(c.beams.fracture_energy == 18.0);
  CHECK(c.contact.plastic_limit == 40e3);
  CHECK(c.contact.friction_ice_ice == 0.34);
  CHECK(c.contact.friction_ice_structure == 0.07);
  CHECK(c.water.enabled);
  CHECK(c.water.density == 1000.0);
  CHECK(c.water.drag_coefficient == 1.0);
  CHECK(c.dt == 0.0);  // auto
  CHECK(c.duration == 330.0);
  CHECK(c.drive.speed == 0.05);
  CHECK(!c.ice_cover.enabled);
  CHECK(c.structures.empty());
  CHECK(c.mesh.options.elements == 1422);
  CHECK(c.mesh.options.thickness == c.ice_thickness);
  // The resolved case holds every default key.
  const json r = json::parse(c.resolved_json);
  const json d = json::parse(case_defaults());
  for (auto it = d.begin(); it != d.end(); ++it) {
    REQUIRE(r.contains(it.key()));
    if (it.value().is_object())
      for (auto k = it.value().begin(); k != it.value().end(); ++k) CHECK(r[it.key()].contains(k.key()));
  }
  CHECK(r["time"]["dt"] == "auto");
}

TEST_CASE("case: structure entries get their type's defaults", "[io][case]") {
  const Case c = parse_case(R"({"structures": [{"type": "inclined_plane", "angle_deg": 45.0},
                                               {"type": "cone", "name": "c1", "waterline_radius": 2.0}]})");
  REQUIRE(c.structures.size() == 2);
  CHECK(c.structures[0].type == StructureType::inclined_plane);
  CHECK(c.structures[0].angle_deg == 45.0);
  CHECK(c.structures[0].name == "plane");
  CHECK(c.structures[0].thickness == 0.1);
  CHECK(c.structures[1].type == StructureType::cone);
  CHECK(c.structures[1].waterline_radius == 2.0);
  CHECK(c.structures[1].segments == 32);
  const json r = json::parse(c.resolved_json);
  CHECK(r["structures"][0]["gap"] == 0.01);
  CHECK(r["structures"][1]["placement"] == "edge");
}

TEST_CASE("case: unknown keys are errors with a did-you-mean hint", "[io][case]") {
  CHECK_THAT(error_of(R"({"beams": {"youngs_modulos": 1e6}})"),
             Catch::Contains("unknown key 'beams.youngs_modulos'") && Catch::Contains("did you mean 'beams.youngs_modulus'?"));
  CHECK_THAT(error_of(R"({"watr": {}})"), Catch::Contains("unknown key 'watr'") && Catch::Contains("did you mean 'water'?"));
  // A key in the wrong section: the hint names the right place.
  CHECK_THAT(error_of(R"({"ice": {"fracture_energy": 18}})"), Catch::Contains("did you mean 'beams.fracture_energy'?"));
  CHECK_THAT(error_of(R"({"structures": [{"type": "inclined_plane", "angle": 50}]})"),
             Catch::Contains("unknown key 'structures.0.angle'") && Catch::Contains("'structures.0.angle_deg'"));
  CHECK_THAT(error_of(R"({"structures": [{"type": "inclined_plain"}]})"), Catch::Contains("did you mean 'inclined_plane'?"));
  // Nothing close: the valid keys are listed.
  CHECK_THAT(error_of(R"({"time": {"zzzzzzzzzz": 1}})"), Catch::Contains("valid keys here: dt duration safety_factor"));
  CHECK_THAT(error_of(R"({"beams": {"youngs_modulos": 1e6}})"), Catch::StartsWith("test.json: "));
}

TEST_CASE("case: out-of-range and mistyped values name the key", "[io][case]") {
  CHECK_THAT(error_of(R"({"ice": {"density": -930}})"), Catch::Contains("'ice.density'") && Catch::Contains("> 0"));
  CHECK_THAT(error_of(R"({"beams": {"poisson_ratio": 0.5}})"), Catch::Contains("'beams.poisson_ratio' = 0.5 is out of range"));
  CHECK(error_of(R"({"beams": {"poisson_ratio": 0.49}})").empty());
  CHECK_THAT(error_of(R"({"time": {"dt": 0}})"), Catch::Contains("'time.dt'"));
  CHECK_THAT(error_of(R"({"time": {"dt": -1e-4}})"), Catch::Contains("'time.dt'"));
  CHECK_THAT(error_of(R"({"time": {"dt": "fast"}})"), Catch::Contains("'time.dt' must be a number"));
  CHECK_THAT(error_of(R"({"time": {"safety_factor": 1.5}})"), Catch::Contains("'time.safety_factor'"));
  CHECK_THAT(error_of(R"({"water": {"density": 900}})"), Catch::Contains("lighter than water.density"));
  CHECK_THAT(error_of(R"({"mesh": {"elements": 10.5}})"), Catch::Contains("'mesh.elements' must be a whole number"));
  CHECK_THAT(error_of(R"({"beams": {"calibrate": 1}})"), Catch::Contains("'beams.calibrate' must be true or false"));
  CHECK_THAT(error_of(R"({"structures": [{"type": "inclined_plane", "angle_deg": 90}]})"),
             Catch::Contains("'structures.0.angle_deg'"));
  CHECK_THAT(error_of(R"({"structures": [{"type": "wall", "top": -1, "bottom": 0}]})"),
             Catch::Contains("'structures.0.top' must be above"));
  CHECK_THAT(error_of(R"({"structures": [{"type": "wall"}, {"type": "wall"}]})"), Catch::Contains("used twice"));
  CHECK_THAT(error_of(R"({"output": {"frame_interval": 0}})"), Catch::Contains("'output.frame_interval'"));
  CHECK_THAT(error_of("{\"ice\": "), Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of("[1, 2]"), Catch::Contains("must be a JSON object"));
  CHECK_THAT(error_of(R"({"schema_version": 7})"), Catch::Contains("'schema_version'"));
}

TEST_CASE("case: --set overrides, checked like the file", "[io][case]") {
  const Case c = parse_case(R"({"structures": [{"type": "inclined_plane"}]})",
                            {"beams.youngs_modulus=80e6", "time.dt=5e-5", "structures.0.angle_deg=45",
                             "name=my run", "water.enabled=false"});
  CHECK(c.beams.youngs_modulus == 80e6);
  CHECK(c.dt == 5e-5);
  CHECK(c.structures[0].angle_deg == 45.0);
  CHECK(c.name == "my run");
  CHECK(!c.water.enabled);
  CHECK(json::parse(c.resolved_json)["beams"]["youngs_modulus"] == 80e6);
  CHECK_THAT(error_of("{}", {"beams.youngs_modulos=1"}), Catch::Contains("did you mean 'beams.youngs_modulus'?"));
  CHECK_THAT(error_of("{}", {"beams.poisson_ratio=0.7"}), Catch::Contains("'beams.poisson_ratio'"));
  CHECK_THAT(error_of("{}", {"novalue"}), Catch::Contains("key.path=value"));
  CHECK_THAT(error_of("{}", {"structures.0.angle_deg=45"}), Catch::Contains("the list has 0 entries"));
}

TEST_CASE("case: relative mesh files resolve against the case's folder", "[io][case]") {
  const Case c = parse_case(R"({"mesh": {"file": "meshes/m.h5"}})", {}, "/data/cases", "x.json");
  CHECK(c.mesh.file == "/data/cases/meshes/m.h5");
  CHECK(json::parse(c.resolved_json)["mesh"]["file"] == "/data/cases/meshes/m.h5");
}

TEST_CASE("case: edit distance", "[io][case]") {
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("same", "same") == 0);
}

TEST_CASE("case: the shipped cases parse", "[io][case]") {
  std::vector<std::string> cases = {std::string(ICE_SOURCE_DIR) + "/cases/saarinen2000/case.json"};
  for (const auto& e : std::filesystem::directory_iterator(std::string(ICE_SOURCE_DIR) + "/cases/verify"))
    if (e.path().extension() == ".json") cases.push_back(e.path().string());
  CHECK(cases.size() >= 5);
  for (const auto& p : cases) {
    INFO(p);
    CHECK_NOTHROW(load_case(p));
  }
  // The Saarinen case holds the paper's Table 1 values.
  const Case c = load_case(cases[0]);
  CHECK(c.ice_thickness == 0.045);
  CHECK(c.mesh.width == 4.6);
  CHECK(c.mesh.length == 17.5);
  CHECK(c.ice_density == 930.0);
  CHECK(c.drive.speed == 0.05);
  CHECK(c.dt == 1e-4);
  CHECK(c.duration == 330.0);
  CHECK(c.beams.youngs_modulus == 70e6);
  CHECK(c.contact.friction_ice_structure == 0.07);
  REQUIRE(c.structures.size() == 1);
  CHECK(c.structures[0].angle_deg == 50.0);
  CHECK(c.structures[0].width == 4.6);
  CHECK(c.ice_cover.enabled);
  CHECK(c.ice_cover.gap == c.ice_thickness);
}

TEST_CASE("case: external loads", "[io][case]") {
  const Case c = parse_case(R"({"loads": [{"region": "x<0.1", "force": [0, 0, -5.5]}]})");
  REQUIRE(c.loads.size() == 1);
  CHECK(c.loads[0].region == "x<0.1");
  CHECK(c.loads[0].force == Vec3(0, 0, -5.5));
  CHECK_THAT(error_of(R"({"loads": [{"region": "x<0.1", "forse": [0, 0, 1]}]})"), Catch::Contains("did you mean 'loads.0.force'?"));
  CHECK_THAT(error_of(R"({"loads": [{"force": [0, 0, 1]}]})"), Catch::Contains("'loads.0.region'"));
  CHECK_THAT(error_of(R"({"loads": [{"region": "all", "force": [0, 1]}]})"), Catch::Contains("list of 3 numbers"));
}
