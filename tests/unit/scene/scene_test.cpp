// Scene assembly: placement of the sheet, the driven band, the ice cover and
// the structures, against closed-form geometry.
#include <catch2/catch.hpp>

#include <cmath>

#include "ice/scene.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

using namespace ice;

namespace {

// A small regular mesh is enough: 2 x 1 m sheet, 24 cells.
SheetMesh small_mesh(double h = 0.045) {
  MeshOptions o;
  o.thickness = h;
  o.elements = 24;
  o.seed = 3;
  return make_sheet_mesh(rect_outline(1.0, 2.0), o);
}

Case small_case(const std::string& extra = "") {
  return parse_case(R"({"mesh": {"shape": "rect", "width": 1.0, "length": 2.0, "elements": 24, "seed": 3})" +
                    (extra.empty() ? std::string() : ", " + extra) + "}");
}

Vec3 world_vertex(const Model& m, int body, int v) { return m.shape[body].vertices[v] + m.initial_position[body]; }

double min_z(const Model& m, int body) {
  double z = 1e300;
  for (size_t v = 0; v < m.shape[body].vertices.size(); ++v) z = std::min(z, world_vertex(m, body, int(v)).z());
  return z;
}

// Largest signed distance of a world point to a body's face planes: 0 on
// the surface, < 0 inside.
double plane_distance(const Model& m, int body, const Vec3& p) {
  double d = -1e300;
  for (const auto& pl : m.shape[body].planes) d = std::max(d, pl.signed_distance(p - m.initial_position[body]));
  return d;
}

}  // namespace

TEST_CASE("scene: ice floats at its hydrostatic draft, far end driven", "[io][scene]") {
  const Case c = small_case();
  const SheetMesh mesh = small_mesh();
  SceneSummary s;
  const Model m = build_model(c, mesh, &s);
  REQUIRE(m.body_count() == mesh.cell_count());
  CHECK(m.beam_count() == mesh.beam_count());
  const double draft = 930.0 / 1000.0 * 0.045;
  CHECK(s.draft == Approx(draft).epsilon(1e-14));
  for (int i = 0; i < m.body_count(); ++i) {
    CHECK(min_z(m, i) == Approx(-draft).margin(1e-12));
    CHECK(m.initial_position[i].z() == Approx(-draft + 0.0225).margin(1e-12));
    CHECK(m.role[i] == BodyRole::ice);
    // Driven: exactly the cells with a vertex on x = 2 (the far end).
    bool far = false;
    for (const auto& v : mesh.cells[i]) far = far || v.x() > 2.0 - 1e-9;
    CHECK((m.kind[i] == BodyKind::driven) == far);
  }
  CHECK(s.driven_bodies > 0);
  CHECK(m.drive_velocity == Vec3(-0.05, 0, 0));
  CHECK(m.switches.water);
  CHECK(m.structures.empty());
}

TEST_CASE("scene: driven band and region selections", "[io][scene]") {
  const SheetMesh mesh = small_mesh();
  const auto band = driven_cells(small_case(R"("drive": {"band": 0.6})"), mesh);
  for (int i = 0; i < mesh.cell_count(); ++i) {
    const bool in = std::binary_search(band.begin(), band.end(), i);
    CHECK(in == (mesh.cell_centroid(i).x() >= 2.0 - 0.6));
  }
  const auto pred = driven_cells(small_case(R"("drive": {"region": "x<0.5"})"), mesh);
  CHECK(pred == select_cells(mesh, "x<0.5"));
  CHECK_THROWS_WITH(driven_cells(small_case(R"("drive": {"region": "nonsense"})"), mesh),
                    Catch::Contains("'drive.region' = 'nonsense'"));
  CHECK(driven_cells(small_case(R"("drive": {"enabled": false})"), mesh).empty());
}

TEST_CASE("scene: inclined plane surface at 50 degrees, gap in front of the ice bottom", "[io][scene]") {
  const Case c = small_case(R"("structures": [{"type": "inclined_plane", "gap": 0.02, "top": 0.4, "bottom": -0.3}])");
  const Model m = build_model(c, small_mesh());
  REQUIRE(m.structures.size() == 1);
  const Structure& st = m.structures[0];
  CHECK(st.name == "plane");
  CHECK(st.width == Approx(1.0).epsilon(1e-12));  // 0: the sheet's width
  REQUIRE(st.bodies.size() == 1);
  const int b = st.bodies[0];
  CHECK(m.kind[b] == BodyKind::fixed);
  CHECK(m.role[b] == BodyRole::structure);
  CHECK(m.structure_of[b] == 0);
  const double a = 50.0 * pi / 180, draft = 0.93 * 0.045;
  const Vec3 n(std::sin(a), 0, std::cos(a));
  bool found = false;
  for (const auto& pl : m.shape[b].planes)
    if ((pl.normal - n).norm() < 1e-12) {
      found = true;
      // The surface passes through (-gap, y, -draft) for every y in the width.
      for (double y : {-0.4, 0.0, 0.4})
        CHECK(pl.signed_distance(Vec3(-0.02, y, -draft) - m.initial_position[b]) == Approx(0).margin(1e-12));
    }
  CHECK(found);
  // Top and bottom heights.
  double zmax = -1e300, zmin = 1e300;
  for (size_t v = 0; v < m.shape[b].vertices.size(); ++v) {
    zmax = std::max(zmax, world_vertex(m, b, int(v)).z());
    zmin = std::min(zmin, world_vertex(m, b, int(v)).z());
  }
  CHECK(zmax == Approx(0.4).margin(1e-12));
  CHECK(zmin == Approx(-0.3 - 0.1 * std::cos(a)).margin(1e-12));  // the slab's back edge at the toe
  // No ice element overlaps the plane at t = 0.
  for (int i = 0; i < b; ++i)
    for (size_t v = 0; v < m.shape[i].vertices.size(); ++v) CHECK(plane_distance(m, b, world_vertex(m, i, int(v))) > 0);
}

TEST_CASE("scene: wall and cone placed by their gap", "[io][scene]") {
  const Case c = small_case(R"("structures": [{"type": "wall", "gap": 0.03, "width": 0.5},
                                                {"type": "cone", "name": "c", "gap": 0.05, "waterline_radius": 0.3,
                                                 "angle_deg": 60, "y": 2.0}])");
  const Model m = build_model(c, small_mesh());
  REQUIRE(m.structures.size() == 2);
  const int wall = m.structures[0].bodies[0], cone = m.structures[1].bodies[0];
  CHECK(m.structures[0].width == 0.5);
  CHECK(m.structures[1].width == Approx(0.6));
  double xmax = -1e300;
  for (size_t v = 0; v < m.shape[wall].vertices.size(); ++v) xmax = std::max(xmax, world_vertex(m, wall, int(v)).x());
  CHECK(xmax == Approx(-0.03).margin(1e-12));
  // The cone's facet facing +x touches (-gap, y, -draft); its radius at the ice bottom is r_w + draft / tan(angle).
  const double draft = 0.93 * 0.045;
  CHECK(plane_distance(m, cone, Vec3(-0.05, 2.0, -draft)) == Approx(0).margin(1e-12));
  const double r_bottom = 0.3 + draft / std::tan(60 * pi / 180);
  const Vec3 axis_point(-0.05 - r_bottom, 2.0, -draft);
  // Tangent facets: the axis point is r sin(angle) from the slanted facet planes.
  CHECK(plane_distance(m, cone, axis_point) == Approx(-r_bottom * std::sin(60 * pi / 180)).margin(1e-12));
}

TEST_CASE("scene: static ice cover beside the strip behind a gap of h", "[io][scene]") {
  const Case c = small_case(R"("ice_cover": {"enabled": true, "width": 0.7, "blocks": 2})");
  SceneSummary s;
  const Model m = build_model(c, small_mesh(), &s);
  REQUIRE(m.structures.size() == 2);
  CHECK(s.cover_bodies == 4);
  for (int k = 0; k < 2; ++k) {
    const Structure& st = m.structures[k];
    CHECK(st.type == StructureType::ice_cover);
    CHECK(st.width == Approx(2.0).epsilon(1e-12));
    REQUIRE(st.bodies.size() == 2);
    for (int b : st.bodies) {
      CHECK(m.role[b] == BodyRole::ice_cover);
      CHECK(m.kind[b] == BodyKind::fixed);
      CHECK(min_z(m, b) == Approx(-0.93 * 0.045).margin(1e-12));
      double ymin = 1e300, ymax = -1e300;
      for (size_t v = 0; v < m.shape[b].vertices.size(); ++v) {
        ymin = std::min(ymin, world_vertex(m, b, int(v)).y());
        ymax = std::max(ymax, world_vertex(m, b, int(v)).y());
      }
      if (k == 0) CHECK(ymin == Approx(0.5 + 0.045).margin(1e-12));
      else CHECK(ymax == Approx(-0.5 - 0.045).margin(1e-12));
      CHECK(ymax - ymin == Approx(0.7).margin(1e-12));
    }
  }
}

TEST_CASE("scene: the ice cover reaches `ahead` past the sheet's edge, beside the structures", "[io][scene]") {
  for (const double ahead : {0.0, 0.3}) {
    const Case c = small_case(R"("ice_cover": {"enabled": true, "blocks": 3, "ahead": )" + std::to_string(ahead) + "}");
    const Model m = build_model(c, small_mesh());
    double ice_lo = 1e300, ice_hi = -1e300, cover_lo = 1e300, cover_hi = -1e300;
    for (int b = 0; b < m.body_count(); ++b)
      for (size_t v = 0; v < m.shape[b].vertices.size(); ++v) {
        const double x = world_vertex(m, b, int(v)).x();
        if (m.role[b] == BodyRole::ice) ice_lo = std::min(ice_lo, x), ice_hi = std::max(ice_hi, x);
        if (m.role[b] == BodyRole::ice_cover) cover_lo = std::min(cover_lo, x), cover_hi = std::max(cover_hi, x);
      }
    INFO("ahead " << ahead);
    CHECK(cover_lo == Approx(ice_lo - ahead).margin(1e-12));
    CHECK(cover_hi == Approx(ice_hi).margin(1e-12));
  }
}

TEST_CASE("scene: mesh thickness must match the case", "[io][scene]") {
  CHECK_THROWS_WITH(build_model(small_case(), small_mesh(0.05)), Catch::Contains("mesh") || Catch::Contains("thickness"));
}

TEST_CASE("scene: time step from the stable limit; a dt above it is refused", "[io][scene]") {
  {
    const Case c = small_case();
    Model m = build_model(c, small_mesh());
    const TimeStepChoice t = choose_time_step(c, m);
    CHECK(t.automatic);
    CHECK(t.limit == stable_time_step(m));
    CHECK(m.dt == 0.5 * t.limit);
  }
  const double limit = [] {
    Model m = build_model(small_case(), small_mesh());
    return stable_time_step(m);
  }();
  const std::string above = "\"time\": {\"dt\": " + std::to_string(1.5 * limit) + "}";
  const Case c = small_case(above);
  Model m = build_model(c, small_mesh());
  CHECK_THROWS_WITH(choose_time_step(c, m), Catch::Contains("above the stable limit") && Catch::Contains("--force"));
  CHECK(choose_time_step(c, m, true).dt == c.dt);
}

TEST_CASE("scene: external loads split equally over their cells", "[io][scene]") {
  const Case c = small_case(R"("loads": [{"region": "x<0.5", "force": [0, 0, -6]}, {"region": "all", "force": [1, 0, 0]}])");
  const SheetMesh mesh = small_mesh();
  const Model m = build_model(c, mesh);
  const auto f = external_forces(c, mesh, m);
  REQUIRE(f.size() == static_cast<size_t>(m.body_count()));
  const auto edge = select_cells(mesh, "x<0.5");
  REQUIRE(!edge.empty());
  Vec3 total = Vec3::Zero();
  for (int i = 0; i < m.body_count(); ++i) {
    const bool in = std::binary_search(edge.begin(), edge.end(), i);
    CHECK(f[i].z() == Approx(in ? -6.0 / edge.size() : 0.0).margin(1e-15));
    CHECK(f[i].x() == Approx(1.0 / m.body_count()).epsilon(1e-14));
    total += f[i];
  }
  CHECK((total - Vec3(1, 0, -6)).norm() < 1e-12);
  CHECK(external_forces(small_case(), mesh, m).empty());
}

TEST_CASE("scene_warnings: an unpushed sheet, a structure beside or behind its path, ice inside a structure", "[io][scene]") {
  const auto warnings_of = [](const std::string& extra) {
    const Case c = small_case(extra);
    return scene_warnings(c, build_model(c, case_mesh(c)));
  };
  // The 1 x 2 m sheet (x 0 .. 2, y -0.5 .. 0.5) pushed in -x onto a plane at its x = 0 end: nothing to say.
  CHECK(warnings_of(R"("structures": [{"type": "inclined_plane"}])").empty());
  CHECK(warnings_of("").empty());  // no structure, no drive to check
  const auto only = [](const std::vector<std::string>& w, const std::string& text) {
    INFO(w.size() << " warnings; first: " << (w.empty() ? std::string() : w.front()));
    return w.size() == 1 && w.front().find(text) != std::string::npos;
  };
  CHECK(only(warnings_of(R"("structures": [{"type": "inclined_plane"}], "drive": {"speed": 0})"), "drive.speed = 0"));
  CHECK(only(warnings_of(R"("structures": [{"type": "inclined_plane", "y": 50, "width": 1.0}])"),
             "'plane' is beside the path of the sheet (across the drive from 49.5 to 50.5 m, the sheet from -0.5 to 0.5 m)"));
  CHECK(only(warnings_of(R"("structures": [{"type": "inclined_plane"}], "drive": {"direction": [1, 0, 0]})"),
             "'plane' is behind the sheet"));
  // A cone of 0.3 m waterline radius centred at x = 1 inside the sheet: the
  // elements whose centroids it holds, counted exactly.
  const Case c = small_case(R"("structures": [{"type": "cone", "placement": "centred", "x": 1.0, "waterline_radius": 0.3, "top": 0.2, "bottom": -0.2}])");
  const Model m = build_model(c, case_mesh(c));
  std::int64_t inside = 0;
  for (int i = 0; i < m.body_count(); ++i) {
    if (m.role[i] != BodyRole::ice) continue;
    const int cone = m.structures.at(0).bodies.at(0);
    inside += plane_distance(m, cone, m.initial_position[i]) < 0.0;
  }
  REQUIRE(inside > 0);
  CHECK(only(scene_warnings(c, m), std::to_string(inside) + " ice elements start inside structure 'cone'"));
}
