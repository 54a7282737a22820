// ParaView opens what icesim and icemesh write: a short run and a mesh are
// read with ParaView's own XDMF readers under pvbatch (Debian's
// python3-paraview, in the Makefile's DEB_PACKAGES), through
// tests/regression/paraview_read.py. Every time step, block, cell and point
// count and array name must match the HDF5 files, the points must move with
// the frames, and the reader must print nothing else: no error, no warning.
// (The Xdmf3 reader cannot read run.xdmf's frames; it must still open it.)
#include <catch2/catch.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"

using namespace ice;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A 1 x 2 m sheet of 24 elements pushed onto a 50 degree plane for 0.08 s,
// a frame every 4 ms (the case of icesim_run_test.cpp).
const char* const small_case = R"({
  "name": "paraview",
  "time": {"duration": 0.08},
  "drive": {"speed": 0.5},
  "structures": [{"type": "inclined_plane", "gap": 0.002, "top": 0.3, "bottom": -0.3}],
  "mesh": {"shape": "rect", "width": 1.0, "length": 2.0, "elements": 24, "seed": 5},
  "output": {"frame_interval": 0.004, "load_interval": 0.001}
})";

// A path in single quotes, for the shell.
std::string quoted(const std::string& path) {
  std::string q = "'";
  q += path;
  q += "'";
  return q;
}

// What the reader saw (paraview_read.py's JSON); fails the test on any other
// output of pvbatch (unless quiet is false), or when pvbatch is missing.
json paraview_read(const std::string& reader, const std::string& xdmf, bool quiet = true) {
  const test::CommandResult which = test::run_command("command -v pvbatch");
  INFO("pvbatch not found: install python3-paraview (Debian; `make deps` installs it)");
  REQUIRE(which.status == 0);
  const std::string script = std::string(ICE_SOURCE_DIR) + "/tests/regression/paraview_read.py";
  const test::CommandResult r =
      test::run_command("pvbatch --no-mpi --disable-registry " + quoted(script) + " " + reader + " " + quoted(xdmf));
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string tag = "paraview_read: ";
  const std::size_t at = r.output.find(tag);
  REQUIRE(at != std::string::npos);
  const std::size_t end = r.output.find('\n', at);
  REQUIRE(end != std::string::npos);
  // Nothing but the report line: no error or warning text from the reader.
  std::string rest = r.output;
  rest.erase(at, end + 1 - at);
  if (quiet) CHECK(rest == "");
  return json::parse(r.output.substr(at + tag.size(), end - at - tag.size()));
}

// Block `index` in the order the sidecar lists the grids; its name, when
// the reader gives one (the XDMF Reader does, with a "[step]" suffix; the
// Xdmf3 reader leaves it empty), must be the grid's.
const json& block(const json& step, std::size_t index, const std::string& name) {
  const json& b = step.at("blocks").at(index);
  const std::string seen = b.at("name").get<std::string>();
  if (!seen.empty()) CHECK(seen.substr(0, seen.find('[')) == name);
  return b;
}

std::map<std::string, int> arrays(const json& b, const char* kind) {
  return b.at(kind).get<std::map<std::string, int>>();
}

std::array<double, 3> point(const json& b, const char* which) {
  return b.at(which).get<std::array<double, 3>>();
}

// Row `row` of frame k of a [frames x rows x 3] float32 dataset, as ParaView holds it.
std::array<double, 3> frame_point(const std::vector<float>& data, std::size_t rows, int k, std::size_t row) {
  const std::size_t i = (static_cast<std::size_t>(k) * rows + row) * 3;
  return {data[i], data[i + 1], data[i + 2]};
}

// The small case's run file in d.
void run_small_case(const test::TempDir& d) {
  std::ofstream(d / "case.json") << small_case;
  const test::CommandResult sim =
      test::run_tool("icesim", quoted(d / "case.json") + " -o " + quoted(d / "run.h5") + " --threads 1 -q");
  INFO(sim.output);
  REQUIRE(sim.status == 0);
}

}  // namespace

TEST_CASE("paraview: the XDMF Reader reads every frame of run.xdmf without a message", "[regression][paraview]") {
  test::TempDir d("paraview_run_");
  run_small_case(d);

  RunReader run(d / "run.h5");
  const int F = run.frame_count(), n = run.body_count(), nb = static_cast<int>(run.beams().size());
  h5::File f = h5::File::open_read(d / "run.h5");
  const std::size_t nv = f.shape("/model/vertices")[0], nt = f.shape("/model/triangles")[0];
  const auto vertices = f.read<float>("/frames/vertex_position");
  const auto centroids = f.read<float>("/frames/position");
  REQUIRE(F >= 10);  // t = 0 and about every 4 ms to 0.08 s
  CHECK(n == 25);    // 24 elements and the plane

  const json seen = paraview_read("XDMFReader", d / "run.xdmf");
  CHECK(seen.at("times").get<std::vector<double>>() == run.frame_times());
  REQUIRE(seen.at("steps").size() == static_cast<std::size_t>(F));
  for (int k = 0; k < F; ++k) {
    INFO("frame " << k);
    const json& step = seen.at("steps").at(static_cast<std::size_t>(k));
    REQUIRE(step.at("blocks").size() == 3);
    const json& bodies = block(step, 0, "bodies");
    CHECK(bodies.at("cells") == nt);
    CHECK(bodies.at("points") == nv);
    const int snt = static_cast<int>(nt);
    CHECK(arrays(bodies, "cell_arrays") ==
          std::map<std::string, int>{{"body", snt}, {"role", snt}, {"kind", snt}, {"speed", snt}, {"damage", snt}});
    CHECK(arrays(bodies, "point_arrays").empty());
    // The frame's own points (a geometry cached from another frame fails here).
    CHECK(point(bodies, "first_point") == frame_point(vertices, nv, k, 0));
    CHECK(point(bodies, "last_point") == frame_point(vertices, nv, k, nv - 1));

    const json& beams = block(step, 1, "beams");
    CHECK(beams.at("cells") == nb);
    CHECK(beams.at("points") == n);
    CHECK(arrays(beams, "cell_arrays") == std::map<std::string, int>{{"damage", nb}});
    CHECK(arrays(beams, "point_arrays").empty());
    CHECK(point(beams, "first_point") == frame_point(centroids, n, k, 0));

    const json& points = block(step, 2, "centroids");
    CHECK(points.at("cells") == n);
    CHECK(points.at("points") == n);
    CHECK(arrays(points, "cell_arrays").empty());
    CHECK(arrays(points, "point_arrays") == std::map<std::string, int>{{"velocity", n}});
    CHECK(point(points, "last_point") == frame_point(centroids, n, k, n - 1));
  }
  // The sheet moved: the frames differ.
  CHECK(frame_point(vertices, nv, 0, 0) != frame_point(vertices, nv, F - 1, 0));
}

// The Xdmf3 readers follow no XML reference and read no HyperSlab (the
// header of libice/src/io/xdmf.cpp): they show run.xdmf without its points
// and per-frame fields and say so, but must open it, not abort ParaView.
TEST_CASE("paraview: the Xdmf3 reader opens run.xdmf without aborting", "[regression][paraview]") {
  test::TempDir d("paraview_run3_");
  run_small_case(d);
  RunReader run(d / "run.h5");
  const json seen = paraview_read("Xdmf3ReaderS", d / "run.xdmf", false);
  CHECK(seen.at("times").get<std::vector<double>>() == run.frame_times());
  REQUIRE(seen.at("steps").size() == static_cast<std::size_t>(run.frame_count()));
  const json& last = seen.at("steps").back();
  REQUIRE(last.at("blocks").size() == 3);
  CHECK(block(last, 0, "bodies").at("cells") == h5::File::open_read(d / "run.h5").shape("/model/triangles")[0]);
  CHECK(block(last, 1, "beams").at("cells") == run.beams().size());
}

namespace {

// A 1 x 2 m mesh of 24 cells with a region, and what ParaView must see in it.
void check_mesh(const std::string& reader) {
  test::TempDir d("paraview_mesh_" + reader + "_");
  const test::CommandResult mesh = test::run_tool(
      "icemesh", "rect --width 1 --length 2 --thickness 0.045 --elements 24 --seed 5 --tag 'front:x<0.5' -o " +
                     quoted(d / "mesh.h5"));
  INFO(mesh.output);
  REQUIRE(mesh.status == 0);
  h5::File f = h5::File::open_read(d / "mesh.h5");
  const auto cell_vertices = f.read<double>("/mesh/cell_vertices");
  const auto cell_centroids = f.read<double>("/xdmf/cell_centroids");
  const int n = static_cast<int>(f.shape("/mesh/cell_generator")[0]);
  const int nb = static_cast<int>(f.shape("/mesh/beam_cells")[0]);
  const int nv = static_cast<int>(f.shape("/mesh/cell_vertices")[0]);
  REQUIRE(n == 24);

  const json seen = paraview_read(reader, d / "mesh.xdmf");
  CHECK(seen.at("times").empty());
  REQUIRE(seen.at("steps").size() == 1);
  const json& step = seen.at("steps").at(0);
  REQUIRE(step.at("blocks").size() == 2);
  const json& cells = block(step, 0, "cells");
  CHECK(cells.at("cells") == n);
  CHECK(cells.at("points") == nv);
  CHECK(arrays(cells, "cell_arrays") ==
        std::map<std::string, int>{{"area", n}, {"on_boundary", n}, {"generator", n}, {"region front", n}});
  CHECK(arrays(cells, "point_arrays").empty());
  // Plan points at z = 0 (float64 in the file; ParaView may hold them as float32).
  const auto p = point(cells, "first_point");
  CHECK(p[0] == Approx(cell_vertices[0]).margin(1e-6));
  CHECK(p[1] == Approx(cell_vertices[1]).margin(1e-6));
  CHECK(p[2] == 0.0);
  const json& beams = block(step, 1, "beams");
  CHECK(beams.at("cells") == nb);
  CHECK(beams.at("points") == n);
  CHECK(arrays(beams, "cell_arrays") == std::map<std::string, int>{{"edge_width", nb}, {"length", nb}});
  const auto q = point(beams, "last_point");
  CHECK(q[0] == Approx(cell_centroids[2 * (n - 1)]).margin(1e-6));
  CHECK(q[1] == Approx(cell_centroids[2 * (n - 1) + 1]).margin(1e-6));
}

}  // namespace

TEST_CASE("paraview: the XDMF Reader reads mesh.xdmf without a message", "[regression][paraview]") {
  check_mesh("XDMFReader");
}

TEST_CASE("paraview: the Xdmf3 reader reads mesh.xdmf without a message", "[regression][paraview]") {
  check_mesh("Xdmf3ReaderS");
}
