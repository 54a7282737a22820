// Centroidal Voronoi sheet meshes: geometry, lattice, convergence,
// determinism (docs/theory.md, "Mesh and beam lattice"; issue 3 acceptance).
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <cstdio>
#include <set>

#include "ice/mesh.hpp"
#include "unit/mesh/scratch.hpp"

using namespace ice;

namespace {

double poly_area(const std::vector<Vec2>& v) {
  double a = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    const Vec2 &p = v[k], &q = v[(k + 1) % v.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

// Strictly independent of the mesher: every turn is a left turn (or straight
// within a relative 1e-9), and the polygon winds once.
bool convex_ccw(const std::vector<Vec2>& v) {
  const size_t n = v.size();
  if (n < 3 || poly_area(v) <= 0) return false;
  double size = 0;
  for (const auto& p : v) size = std::max(size, (p - v[0]).norm());
  double turn = 0;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 e0 = v[(k + 1) % n] - v[k], e1 = v[(k + 2) % n] - v[(k + 1) % n];
    const double c = e0.x() * e1.y() - e0.y() * e1.x();
    if (c < -1e-9 * size * size) return false;
    turn += std::atan2(c, e0.dot(e1));
  }
  return std::abs(turn - 2 * pi) < 1e-6;
}

const SheetMesh& paper_mesh() {  // the paper's coarse lab sheet, built once
  static const SheetMesh m = [] {
    MeshOptions o;
    o.thickness = 0.045;
    o.elements = 1422;
    o.seed = 1;
    o.regions["far-end"] = "x>17.2";
    return make_sheet_mesh(rect_outline(4.6, 17.5), o);
  }();
  return m;
}

SheetMesh small_mesh(std::uint64_t seed, int n = 300) {
  MeshOptions o;
  o.thickness = 0.045;
  o.elements = n;
  o.seed = seed;
  return make_sheet_mesh(rect_outline(1.0, 3.0), o);
}

}  // namespace

TEST_CASE("elements hits N exactly and cells tile the rectangle", "[mesh]") {
  const SheetMesh& m = paper_mesh();
  REQUIRE(m.cell_count() == 1422);
  double area = 0;
  for (const auto& c : m.cells) area += poly_area(c);
  CHECK(std::abs(area - 4.6 * 17.5) <= 1e-9 * 4.6 * 17.5);
  for (int i = 0; i < m.cell_count(); ++i) {
    INFO("cell " << i);
    REQUIRE(convex_ccw(m.cells[i]));
    for (const auto& p : m.cells[i]) {  // inside the outline
      REQUIRE(p.x() >= -1e-12);
      REQUIRE(p.x() <= 17.5 + 1e-12);
      REQUIRE(std::abs(p.y()) <= 2.3 + 1e-12);
    }
  }
  CHECK(m.element_size() == Approx(std::sqrt(4.6 * 17.5 / 1422)).epsilon(1e-12));
}

TEST_CASE("Lloyd converged: every generator within 1e-3 l of its cell centroid", "[mesh]") {
  const SheetMesh& m = paper_mesh();
  const double l = m.element_size();
  CHECK(m.lloyd_final_move < 1e-3 * l);
  CHECK(m.lloyd_iterations > 0);
  double worst = 0;
  for (int i = 0; i < m.cell_count(); ++i)
    worst = std::max(worst, (m.generators[m.cell_generator[i]] - m.cell_centroid(i)).norm());
  CHECK(worst < 1e-3 * l);
  CHECK(worst == Approx(m.lloyd_final_move).epsilon(1e-6));
}

TEST_CASE("beams are exactly the interior shared edges", "[mesh]") {
  const SheetMesh& m = paper_mesh();
  const double tol = 1e-6 * m.element_size();
  // Independent count: shared vertices are bit-identical between neighbours,
  // so an edge shared by two cells appears twice with the same end points.
  auto key = [](const Vec2& a, const Vec2& b) {
    std::array<double, 4> k{a.x(), a.y(), b.x(), b.y()};
    if (std::make_pair(b.x(), b.y()) < std::make_pair(a.x(), a.y())) k = {b.x(), b.y(), a.x(), a.y()};
    return k;
  };
  std::map<std::array<double, 4>, std::vector<int>> edges;
  for (int i = 0; i < m.cell_count(); ++i) {
    const auto& c = m.cells[i];
    for (size_t k = 0; k < c.size(); ++k)
      if ((c[(k + 1) % c.size()] - c[k]).norm() > tol) edges[key(c[k], c[(k + 1) % c.size()])].push_back(i);
  }
  std::set<std::array<int, 2>> shared;
  std::vector<std::uint8_t> boundary(m.cell_count(), 0);
  for (const auto& [e, cells] : edges) {
    REQUIRE(cells.size() <= 2);
    if (cells.size() == 2) shared.insert({std::min(cells[0], cells[1]), std::max(cells[0], cells[1])});
    else boundary[cells[0]] = 1;  // an unshared edge lies on the outline
  }
  REQUIRE(m.beam_count() == static_cast<int>(shared.size()));
  CHECK(std::equal(m.beam_cells.begin(), m.beam_cells.end(), shared.begin()));  // sorted, a < b
  CHECK(m.on_boundary == boundary);

  // Euler for a CVT of a simply connected sheet: beams ~ 3n - 3 - boundary cells.
  const MeshQuality q = mesh_quality(m);
  CHECK(std::abs(q.beams - q.expected_beams) <= 0.01 * q.expected_beams);
  CHECK(std::abs(q.beams - 4072) <= 0.01 * 4072);  // the paper's count
}

TEST_CASE("every beam section is positive and matches its shared edge", "[mesh]") {
  const SheetMesh& m = paper_mesh();
  for (int b = 0; b < m.beam_count(); ++b) {
    const BeamSection s = m.beam_section(b);
    INFO("beam " << b);
    REQUIRE(s.width > 1e-6 * m.element_size());
    REQUIRE(s.height == 0.045);
    REQUIRE(s.length > 0);
    REQUIRE(s.area > 0);
    REQUIRE(s.i_out > 0);
    REQUIRE(s.i_in > 0);
    REQUIRE(s.torsion_j > 0);
    REQUIRE(s.width == Approx((m.beam_edges[b][1] - m.beam_edges[b][0]).norm()));
  }
}

TEST_CASE("rectangular section: closed forms", "[mesh]") {
  const BeamSection s = rectangular_section(0.2, 0.05, 0.3);
  CHECK(s.area == Approx(0.01));
  CHECK(s.i_out == Approx(0.2 * std::pow(0.05, 3) / 12));
  CHECK(s.i_in == Approx(0.05 * std::pow(0.2, 3) / 12));
  // Roark: a = 0.2, c = 0.05, r = 0.25: J = a c^3 (1/3 - 0.21 r (1 - r^4/12)).
  CHECK(s.torsion_j == Approx(0.2 * std::pow(0.05, 3) * (1.0 / 3 - 0.21 * 0.25 * (1 - std::pow(0.25, 4) / 12))));
  // A square: J = 0.1406 a^4 (Timoshenko & Goodier), within the formula's 0.3 %.
  CHECK(rectangular_section(0.1, 0.1, 1).torsion_j == Approx(0.1406e-4).epsilon(3e-3));
}

TEST_CASE("the same seed gives bit-identical meshes, for any thread count", "[mesh]") {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SheetMesh a = small_mesh(7);
  omp_set_num_threads(std::max(2, threads));
  const SheetMesh b = small_mesh(7);
  omp_set_num_threads(threads);
  CHECK(a.generators == b.generators);
  CHECK(a.cells == b.cells);
  CHECK(a.beam_cells == b.beam_cells);
  CHECK(a.beam_edges == b.beam_edges);
  CHECK(a.on_boundary == b.on_boundary);
  CHECK(a.lloyd_iterations == b.lloyd_iterations);
}

TEST_CASE("a different seed gives a different tessellation with the same statistics", "[mesh]") {
  const SheetMesh a = small_mesh(1, 600), b = small_mesh(2, 600);
  REQUIRE(a.cell_count() == b.cell_count());
  int same = 0;
  for (size_t i = 0; i < a.generators.size(); ++i) same += (a.generators[i] - b.generators[i]).norm() < 1e-3;
  CHECK(same < 10);
  const MeshQuality qa = mesh_quality(a), qb = mesh_quality(b);
  CHECK(qa.area_mean == Approx(qb.area_mean).epsilon(1e-12));  // area / n either way
  CHECK(std::abs(qa.beams - qb.beams) <= 0.01 * qa.beams);
  CHECK(std::abs(qa.boundary_cells - qb.boundary_cells) <= 0.1 * qa.boundary_cells);
  CHECK(qa.beam_length_mean == Approx(qb.beam_length_mean).epsilon(0.01));
  CHECK(qa.aspect_mean == Approx(qb.aspect_mean).epsilon(0.03));
  // A CVT is nearly hexagonal: mean beam length close to the hexagon's
  // centre distance sqrt(2 / sqrt 3) l.
  CHECK(qa.beam_length_mean == Approx(std::sqrt(2 / std::sqrt(3.0)) * qa.element_size).epsilon(0.05));
}

TEST_CASE("element size gives N = round(area / l^2)", "[mesh]") {
  MeshOptions o;
  o.element_size = 0.1;
  o.elements = 0;
  const SheetMesh m = make_sheet_mesh(rect_outline(1.0, 2.05), o);
  CHECK(m.cell_count() == 205);
}

TEST_CASE("disc: convex cells tile the polygon", "[mesh]") {
  MeshOptions o;
  o.elements = 400;
  const Outline disc = disc_outline(2.0, 128);
  const SheetMesh m = make_sheet_mesh(disc, o);
  REQUIRE(m.cell_count() == 400);
  double area = 0;
  for (const auto& c : m.cells) {
    REQUIRE(convex_ccw(c));
    area += poly_area(c);
  }
  CHECK(std::abs(area - outline_area(disc)) <= 1e-9 * outline_area(disc));
  CHECK(m.lloyd_final_move < 1e-3 * m.element_size());
}

TEST_CASE("ring: cells cut by the hole stay convex; the hole is the inscribed polygon", "[mesh]") {
  MeshOptions o;
  o.elements = 500;
  const Outline ring = ring_outline(1.0, 3.0, 256);
  const SheetMesh m = make_sheet_mesh(ring, o);
  REQUIRE(m.cell_count() == 500);
  double area = 0;
  for (const auto& c : m.cells) {
    REQUIRE(convex_ccw(c));
    area += poly_area(c);
  }
  // Exactly the meshed outline's area...
  CHECK(std::abs(area - outline_area(m.outline)) <= 1e-9 * area);
  // ... whose hole is inscribed in the given one: vertices on the given
  // 256-gon (within 1e-9 m of radius 1, up to the polygon's own sagitta).
  REQUIRE(m.outline.holes.size() == 1);
  const auto& hole = m.outline.holes[0];
  REQUIRE(hole.size() >= 20);
  CHECK(poly_area(hole) < 0);  // clockwise
  const double sagitta = 1.0 - std::cos(pi / 256);
  for (const auto& p : hole) {
    CHECK(p.norm() <= 1.0 + 1e-9);
    CHECK(p.norm() >= 1.0 - sagitta - 1e-9);
  }
  // The sheet grows only by the lenses between chords and the hole polygon.
  CHECK(area > outline_area(ring));
  CHECK(area < outline_area(ring) + 0.05 * pi * 1.0);
  // Cells touching the hole are boundary cells, and beams follow Euler for
  // an annulus: 3n - 3 - boundary + 3 (expected_beams counts the hole).
  int inner = 0;
  for (int i = 0; i < m.cell_count(); ++i)
    if (m.cell_centroid(i).norm() < 1.0 + m.element_size() * 0.7) {
      CHECK(m.on_boundary[i] == 1);
      ++inner;
    }
  CHECK(inner > 10);
  const MeshQuality q = mesh_quality(m);
  CHECK(q.expected_beams == 3 * q.cells - q.boundary_cells);
  CHECK(std::abs(q.beams - q.expected_beams) <= 0.01 * q.beams);
}

TEST_CASE("non-convex polygon: convex cells, exact count, exact area", "[mesh]") {
  // An L-shaped sheet (one reflex vertex at (1, 1)).
  const Outline L = polygon_outline({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  MeshOptions o;
  o.elements = 300;
  const SheetMesh m = make_sheet_mesh(L, o);
  REQUIRE(m.cell_count() == 300);
  double area = 0;
  for (const auto& c : m.cells) {
    REQUIRE(convex_ccw(c));
    area += poly_area(c);
  }
  CHECK(std::abs(area - 3.0) <= 1e-9 * 3.0);
  // The reflex corner is a vertex of some cell: no cell wraps around it.
  bool corner = false;
  for (const auto& c : m.cells)
    for (const auto& p : c) corner = corner || (p - Vec2(1, 1)).norm() < 1e-12;
  CHECK(corner);
  const MeshQuality q = mesh_quality(m);
  CHECK(std::abs(q.beams - q.expected_beams) <= 0.02 * q.expected_beams);
  // The cell around the reflex corner is cut in two halves, not a sliver.
  CHECK(q.area_min > 0.2 * q.area_mean);
}

TEST_CASE("star polygon from a file: five reflex corners, no slivers", "[mesh]") {
  const std::string path = test::scratch("test_star.csv").string();
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fprintf(f, "x,y\n");
    for (int k = 0; k < 10; ++k) {
      const double r = k % 2 == 0 ? 3.0 : 1.3, a = 2 * pi * k / 10;
      std::fprintf(f, "%.17g,%.17g\n", r * std::cos(a), r * std::sin(a));
    }
    std::fclose(f);
  }
  const Outline star = read_polygon_file(path);
  REQUIRE(star.outer.size() == 10);
  MeshOptions o;
  o.elements = 400;
  const SheetMesh m = make_sheet_mesh(star, o);
  REQUIRE(m.cell_count() == 400);
  double area = 0;
  for (const auto& c : m.cells) {
    REQUIRE(convex_ccw(c));
    area += poly_area(c);
  }
  CHECK(std::abs(area - outline_area(star)) <= 1e-9 * area);
  const MeshQuality q = mesh_quality(m);
  CHECK(q.area_min > 0.05 * q.area_mean);
  CHECK(m.generators.size() < 400u);  // reflex corners split cells, so fewer generators
}

TEST_CASE("polygon files: CSV and JSON, errors name the line", "[mesh]") {
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = test::scratch(name).string();
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return path;
  };
  const Outline a = read_polygon_file(write("sq.json", "{\"vertices\": [[0,0],[0,1],[1,1],[1,0]]}"));
  CHECK(outline_area(a) == Approx(1.0));  // clockwise input made counter-clockwise
  const Outline b = read_polygon_file(write("sq.csv", "# square\n0 0\n1,0\n1;1\n0,1\n"));
  CHECK(outline_area(b) == Approx(1.0));
  CHECK_THROWS_WITH(read_polygon_file(write("bad.csv", "0,0\n1,0\n1,x\n")), Catch::Contains("line 3"));
  CHECK_THROWS_WITH(read_polygon_file(write("bow.csv", "0,0\n1,1\n1,0\n0,1\n")), Catch::Contains("self-intersecting"));
  CHECK_THROWS_AS(read_polygon_file(write("bad.json", "[[0,0],[1,0],[1]]")), Error);
  CHECK_THROWS_AS(read_polygon_file(test::scratch("does-not-exist.csv").string()), Error);
}

TEST_CASE("regions: predicates select cells by centroid", "[mesh]") {
  const SheetMesh& m = paper_mesh();
  std::vector<int> expect;
  for (int i = 0; i < m.cell_count(); ++i)
    if (m.cell_centroid(i).x() > 17.2) expect.push_back(i);
  REQUIRE(!expect.empty());
  CHECK(m.regions.at("far-end") == expect);
  CHECK(select_cells(m, " x > 17.2 ") == expect);
  std::vector<int> band;
  for (int i = 0; i < m.cell_count(); ++i) {
    const Vec2 c = m.cell_centroid(i);
    if (c.x() >= 1 && c.x() < 2 && c.y() > 0 && m.on_boundary[i]) band.push_back(i);
  }
  CHECK(select_cells(m, "x>=1 & x<2 && y>0 & boundary") == band);
  CHECK(select_cells(m, "all").size() == 1422u);
  CHECK(select_cells(m, "boundary").size() + select_cells(m, "interior").size() == 1422u);
  CHECK_THROWS_AS(select_cells(m, "z>1"), Error);
  CHECK_THROWS_AS(select_cells(m, "x=>1"), Error);
  CHECK_THROWS_AS(select_cells(m, "x>abc"), Error);
  CHECK_THROWS_AS(select_cells(m, "x>1&"), Error);
  CHECK_THROWS_AS(select_cells(m, ""), Error);
}

TEST_CASE("bad input is rejected with ice::Error", "[mesh]") {
  MeshOptions o;
  o.elements = 100;
  CHECK_THROWS_AS(rect_outline(0, 1), Error);
  CHECK_THROWS_AS(rect_outline(1, -2), Error);
  CHECK_THROWS_AS(ring_outline(2, 1), Error);
  CHECK_THROWS_AS(disc_outline(-1), Error);
  CHECK_THROWS_AS(polygon_outline({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), Error);  // bow tie
  CHECK_THROWS_AS(polygon_outline({{0, 0}, {1, 0}}), Error);
  o.elements = 1;
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 1), o), Error);
  o.elements = 0;
  o.element_size = -0.1;
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 1), o), Error);
  o.element_size = 0.0;
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 1), o), Error);  // neither given
  o.element_size = 2.0;
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 1), o), Error);  // fewer than 2 cells
  o.element_size = 0.1;
  o.thickness = 1.5;
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 3), o), Error);  // thicker than the sheet is wide
  o.thickness = 0;
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 3), o), Error);
  o.thickness = 0.05;
  o.element_size = 0.25;
  CHECK_THROWS_WITH(make_sheet_mesh(ring_outline(0.1, 3.0, 64), o), Catch::Contains("use smaller elements"));
  o.element_size = 0.1;
  o.regions["x"] = "q<1";
  CHECK_THROWS_AS(make_sheet_mesh(rect_outline(1, 3), o), Error);
}

TEST_CASE("a sheet larger than the machine's memory is refused before meshing, with the estimate", "[mesh]") {
  // 1e9 elements: about 1.6 TB by mesh_memory_estimate, beyond any machine this runs on.
  MeshOptions o;
  o.thickness = 0.045;
  o.elements = 1000000000;
  CHECK(mesh_memory_estimate(1e9) == Approx(1.6e12).epsilon(0.01));
  CHECK_THROWS_WITH(make_sheet_mesh(rect_outline(4.6, 17.5), o),
                    Catch::Contains("1000000000 elements need about 1.6 TB of memory to mesh (1.6 kB per element)"));
  // The estimate bounds what meshing takes: 36 709 elements measured 65 MB.
  CHECK(mesh_memory_estimate(36709) > 65e6);
}
