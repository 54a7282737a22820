// The mesh file: round trip, XDMF sidecar, atomic writes, bad files.
#include <catch2/catch.hpp>
#include <cstdio>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ice/mesh.hpp"
#include "ice/util/h5.hpp"
#include "unit/mesh/scratch.hpp"

using namespace ice;
namespace fs = std::filesystem;

namespace {
using test::scratch;
SheetMesh ring_mesh() {
  MeshOptions o;
  o.elements = 200;
  o.thickness = 0.1;
  o.seed = 3;
  o.regions["inner"] = "r<1.3";
  o.regions["empty"] = "x>100";
  return make_sheet_mesh(ring_outline(1.0, 2.5, 64), o);
}
}  // namespace

TEST_CASE("mesh file round trip keeps every array bit for bit", "[mesh][io]") {
  const SheetMesh m = ring_mesh();
  const std::string path = scratch("ring.h5").string();
  write_mesh(path, m);
  REQUIRE(fs::exists(path));
  REQUIRE(fs::exists(xdmf_path_for(path)));
  const SheetMesh r = read_mesh(path);
  CHECK(r.thickness == m.thickness);
  CHECK(r.cells == m.cells);
  CHECK(r.generators == m.generators);
  CHECK(r.cell_generator == m.cell_generator);
  CHECK(r.on_boundary == m.on_boundary);
  CHECK(r.beam_cells == m.beam_cells);
  CHECK(r.beam_edges == m.beam_edges);
  CHECK(r.outline.outer == m.outline.outer);
  CHECK(r.outline.holes == m.outline.holes);
  CHECK(r.regions == m.regions);
  CHECK(r.regions.at("empty").empty());
  CHECK(r.seed == 3);
  CHECK(r.lloyd_iterations == m.lloyd_iterations);
  CHECK(r.lloyd_final_move == m.lloyd_final_move);

  h5::File f = h5::File::open_read(path);
  CHECK(f.attribute("/", "format") == "ice-fdem-mesh");
  CHECK(f.shape("/mesh/beam_edges") == std::vector<hsize_t>{static_cast<hsize_t>(m.beam_count()), 4});
}

TEST_CASE("XDMF sidecar names the mesh file's datasets with matching sizes", "[mesh][io]") {
  const SheetMesh m = ring_mesh();
  const std::string path = scratch("sidecar.h5").string();
  write_mesh(path, m);
  std::ifstream in(xdmf_path_for(path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string x = ss.str();
  CHECK(x.find("TopologyType=\"Mixed\" NumberOfElements=\"" + std::to_string(m.cell_count()) + "\"") != std::string::npos);
  CHECK(x.find("NumberOfElements=\"" + std::to_string(m.beam_count()) + "\"") != std::string::npos);
  CHECK(x.find("sidecar.h5:/mesh/cell_vertices") != std::string::npos);
  CHECK(x.find("sidecar.h5:/xdmf/region_flags/inner") != std::string::npos);
  CHECK(x.find(".partial") == std::string::npos);
  // The mixed topology is (3, count, ids...) per polygon.
  h5::File f = h5::File::open_read(path);
  const auto topo = f.read<std::int32_t>("/xdmf/cell_topology");
  size_t k = 0, cells = 0, nodes = 0;
  while (k < topo.size()) {
    REQUIRE(topo[k] == 3);
    REQUIRE(topo[k + 1] == static_cast<int>(m.cells[cells].size()));
    nodes += topo[k + 1];
    k += 2 + topo[k + 1];
    ++cells;
  }
  CHECK(cells == static_cast<size_t>(m.cell_count()));
  CHECK(f.shape("/mesh/cell_vertices")[0] == nodes);
}

TEST_CASE("same arguments write identical mesh data", "[mesh][io]") {
  const std::string a = scratch("a.h5").string(), b = scratch("b.h5").string();
  write_mesh(a, ring_mesh());
  write_mesh(b, ring_mesh());
  h5::File fa = h5::File::open_read(a), fb = h5::File::open_read(b);
  for (const char* d : {"/mesh/cell_vertices", "/mesh/generators", "/mesh/beam_edges"})
    CHECK(fa.read<double>(d) == fb.read<double>(d));
  for (const char* d : {"/mesh/cell_vertex_start", "/mesh/beam_cells", "/mesh/regions/inner"})
    CHECK(fa.read<std::int32_t>(d) == fb.read<std::int32_t>(d));
}

TEST_CASE("unwritable output: error, nothing left behind", "[mesh][io]") {
  const SheetMesh m = ring_mesh();
  CHECK_THROWS_AS(write_mesh("/nonexistent-folder/x.h5", m), Error);
  const fs::path dir = scratch("ro");
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const bool root = ::access(dir.c_str(), W_OK) == 0;  // root ignores permissions
  if (!root) {
    CHECK_THROWS_AS(write_mesh((dir / "x.h5").string(), m), Error);
    CHECK(fs::is_empty(dir));
  }
  fs::permissions(dir, fs::perms::owner_all);
  // A folder in place of the file.
  const fs::path target = scratch("is_a_folder.h5");
  fs::create_directories(target);
  CHECK_THROWS_AS(write_mesh(target.string(), m), Error);
  for (const auto& e : fs::directory_iterator(target.parent_path()))
    CHECK(e.path().string().find(".partial") == std::string::npos);
}

TEST_CASE("reading a bad file names the problem", "[mesh][io]") {
  CHECK_THROWS_AS(read_mesh(scratch("missing.h5").string()), Error);
  const std::string junk = scratch("junk.h5").string();
  std::ofstream(junk) << "not hdf5";
  CHECK_THROWS_AS(read_mesh(junk), Error);
  const std::string other = scratch("other.h5").string();
  {
    h5::File f = h5::File::create(other);
    f.set_attribute("/", "format", "something-else");
  }
  CHECK_THROWS_WITH(read_mesh(other), Catch::Contains("not an icemesh mesh file"));
}
