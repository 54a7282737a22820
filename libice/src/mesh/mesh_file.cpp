// The mesh file (docs/file-formats.md, "Mesh file") and its XDMF sidecar.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ice/mesh.hpp"
#include "ice/util/atomic_file.hpp"
#include "ice/util/h5.hpp"
#include "mesh/cell_polygon.hpp"

namespace ice {

namespace {

constexpr const char* format_name = "ice-fdem-mesh";
constexpr const char* format_version = "1";

std::string exact(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::vector<double> flat(const std::vector<Vec2>& v) {
  std::vector<double> out;
  out.reserve(2 * v.size());
  for (const auto& p : v) out.push_back(p.x()), out.push_back(p.y());
  return out;
}

std::vector<Vec2> unflat(const std::vector<double>& d) {
  std::vector<Vec2> v;
  for (size_t k = 0; k + 1 < d.size(); k += 2) v.emplace_back(d[k], d[k + 1]);
  return v;
}

hsize_t sz(size_t n) { return static_cast<hsize_t>(n); }

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string xdmf_text(const SheetMesh& m, const std::string& h5name, size_t topology_size, size_t nv) {
  const size_t n = m.cells.size(), nb = m.beam_cells.size();
  const std::string h5 = xml_escape(h5name);
  std::ostringstream x;
  auto item = [&](const std::string& dims, const std::string& type, int precision, const std::string& path) {
    x << "        <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
      << "\" Format=\"HDF\">" << h5 << ":" << xml_escape(path) << "</DataItem>\n";
  };
  auto attribute = [&](const std::string& name, const std::string& dims, const std::string& type, int precision,
                       const std::string& path) {
    x << "      <Attribute Name=\"" << xml_escape(name) << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    item(dims, type, precision, path);
    x << "      </Attribute>\n";
  };
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  x << "    <!-- Plan view at z = 0: cells as polygons (the prisms span z = 0 .. " << mesh_detail::num(m.thickness)
    << " m), beams as lines between cell centroids. -->\n";
  x << "    <Grid Name=\"cells\" GridType=\"Uniform\">\n";
  x << "      <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << n << "\">\n";
  item(std::to_string(topology_size), "Int", 4, "/xdmf/cell_topology");
  x << "      </Topology>\n      <Geometry GeometryType=\"XY\">\n";
  item(std::to_string(nv) + " 2", "Float", 8, "/mesh/cell_vertices");
  x << "      </Geometry>\n";
  attribute("area", std::to_string(n), "Float", 8, "/xdmf/cell_area");
  attribute("on_boundary", std::to_string(n), "UChar", 1, "/mesh/on_boundary");
  attribute("generator", std::to_string(n), "Int", 4, "/mesh/cell_generator");
  for (const auto& [name, cells] : m.regions)
    attribute("region " + name, std::to_string(n), "UChar", 1, "/xdmf/region_flags/" + name);
  x << "    </Grid>\n";
  x << "    <Grid Name=\"beams\" GridType=\"Uniform\">\n";
  x << "      <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << nb << "\">\n";
  item(std::to_string(nb) + " 2", "Int", 4, "/mesh/beam_cells");
  x << "      </Topology>\n      <Geometry GeometryType=\"XY\">\n";
  item(std::to_string(n) + " 2", "Float", 8, "/xdmf/cell_centroids");
  x << "      </Geometry>\n";
  attribute("edge_width", std::to_string(nb), "Float", 8, "/xdmf/beam_width");
  attribute("length", std::to_string(nb), "Float", 8, "/xdmf/beam_length");
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
  std::filesystem::path p(h5_path);
  if (p.extension() == ".h5" || p.extension() == ".hdf5") p.replace_extension(".xdmf");
  else p += ".xdmf";
  return p.string();
}

void write_mesh(const std::string& path, const SheetMesh& m) {
  const size_t n = m.cells.size(), nb = m.beam_cells.size();
  if (m.on_boundary.size() != n || m.beam_edges.size() != nb || m.cell_generator.size() != n)
    throw Error("internal: inconsistent mesh arrays");
  AtomicPath h5path(path);
  AtomicPath xpath(xdmf_path_for(path));
  std::vector<std::int32_t> start{0}, topology;
  std::vector<double> verts;
  for (const auto& c : m.cells) {
    topology.push_back(3);  // XDMF polygon, then its node count and nodes
    topology.push_back(static_cast<std::int32_t>(c.size()));
    for (size_t k = 0; k < c.size(); ++k) {
      topology.push_back(static_cast<std::int32_t>(verts.size() / 2));
      verts.push_back(c[k].x()), verts.push_back(c[k].y());
    }
    start.push_back(static_cast<std::int32_t>(verts.size() / 2));
  }
  const size_t nv = verts.size() / 2;
  {
    h5::File f = h5::File::create(h5path.temporary());
    f.set_attribute("/", "format", format_name);
    f.set_attribute("/", "format_version", format_version);
    f.write<double>("/mesh/thickness", {m.thickness});
    f.write("/mesh/cell_vertex_start", start, {sz(n + 1)});
    f.write("/mesh/cell_vertices", verts, {sz(nv), 2});
    f.write("/mesh/generators", flat(m.generators), {sz(m.generators.size()), 2});
    std::vector<std::int32_t> gen(m.cell_generator.begin(), m.cell_generator.end());
    f.write("/mesh/cell_generator", gen, {sz(n)});
    f.write("/mesh/on_boundary", m.on_boundary, {sz(n)});
    std::vector<std::int32_t> bc;
    std::vector<double> be;
    for (size_t b = 0; b < nb; ++b) {
      bc.push_back(m.beam_cells[b][0]), bc.push_back(m.beam_cells[b][1]);
      for (const auto& p : m.beam_edges[b]) be.push_back(p.x()), be.push_back(p.y());
    }
    f.write("/mesh/beam_cells", bc, {sz(nb), 2});
    f.write("/mesh/beam_edges", be, {sz(nb), 4});
    f.write("/mesh/outline/outer", flat(m.outline.outer), {sz(m.outline.outer.size()), 2});
    for (size_t j = 0; j < m.outline.holes.size(); ++j)
      f.write("/mesh/outline/hole_" + std::to_string(j), flat(m.outline.holes[j]), {sz(m.outline.holes[j].size()), 2});
    f.create_group("/mesh/regions");
    for (const auto& [name, cells] : m.regions) {
      if (name.find('/') != std::string::npos) throw Error("region name '" + name + "' must not contain '/'");
      std::vector<std::int32_t> c(cells.begin(), cells.end());
      f.write("/mesh/regions/" + name, c, {sz(c.size())});
    }
    f.set_attribute("/mesh", "seed", std::to_string(m.seed));
    f.set_attribute("/mesh", "lloyd_iterations", std::to_string(m.lloyd_iterations));
    f.set_attribute("/mesh", "lloyd_final_move", exact(m.lloyd_final_move));
    f.set_attribute("/mesh", "generator", "icemesh (ice-fdem), centroidal Voronoi tessellation");

    // Derived arrays for the XDMF sidecar (ParaView).
    std::vector<double> area(n), centroids;
    for (size_t i = 0; i < n; ++i) {
      area[i] = m.cell_area(static_cast<int>(i));
      const Vec2 c = m.cell_centroid(static_cast<int>(i));
      centroids.push_back(c.x()), centroids.push_back(c.y());
    }
    std::vector<double> width(nb), length(nb);
    for (size_t b = 0; b < nb; ++b) {
      const BeamSection s = m.beam_section(static_cast<int>(b));
      width[b] = s.width, length[b] = s.length;
    }
    f.write("/xdmf/cell_topology", topology, {sz(topology.size())});
    f.write("/xdmf/cell_area", area, {sz(n)});
    f.write("/xdmf/cell_centroids", centroids, {sz(n), 2});
    f.write("/xdmf/beam_width", width, {sz(nb)});
    f.write("/xdmf/beam_length", length, {sz(nb)});
    for (const auto& [name, cells] : m.regions) {
      std::vector<std::uint8_t> flag(n, 0);
      for (int c : cells) flag.at(static_cast<size_t>(c)) = 1;
      f.write("/xdmf/region_flags/" + name, flag, {sz(n)});
    }
    f.flush();
  }
  {
    std::ofstream x(xpath.temporary());
    x << xdmf_text(m, std::filesystem::path(path).filename().string(), topology.size(), nv);
    if (!x.good()) throw Error("cannot write '" + xpath.target() + "'");
  }
  h5path.commit();
  xpath.commit();
}

SheetMesh read_mesh(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error("mesh file '" + path + "' does not exist");
  h5::File f = h5::File::open_read(path);
  if (f.attribute("/", "format") != format_name)
    throw Error("'" + path + "' is not an icemesh mesh file (format attribute is '" + f.attribute("/", "format") + "')");
  const std::string bad = "mesh file '" + path + "' is inconsistent: ";
  SheetMesh m;
  const auto thick = f.read<double>("/mesh/thickness");
  if (thick.size() != 1 || !(thick[0] > 0)) throw Error(bad + "thickness must be one positive number");
  m.thickness = thick[0];
  const auto start = f.read<std::int32_t>("/mesh/cell_vertex_start");
  std::vector<hsize_t> dims;
  const auto verts = unflat(f.read<double>("/mesh/cell_vertices", &dims));
  if (start.size() < 2 || start.front() != 0 || start.back() != static_cast<std::int32_t>(verts.size()))
    throw Error(bad + "cell_vertex_start does not match cell_vertices");
  const size_t n = start.size() - 1;
  for (size_t i = 0; i < n; ++i) {
    if (start[i + 1] - start[i] < 3) throw Error(bad + "cell " + std::to_string(i) + " has fewer than 3 vertices");
    m.cells.emplace_back(verts.begin() + start[i], verts.begin() + start[i + 1]);
  }
  m.generators = unflat(f.read<double>("/mesh/generators"));
  const auto gen = f.read<std::int32_t>("/mesh/cell_generator");
  m.cell_generator.assign(gen.begin(), gen.end());
  m.on_boundary = f.read<std::uint8_t>("/mesh/on_boundary");
  if (m.on_boundary.size() != n || m.cell_generator.size() != n) throw Error(bad + "per-cell arrays differ in length");
  const auto bc = f.read<std::int32_t>("/mesh/beam_cells");
  const auto be = f.read<double>("/mesh/beam_edges");
  if (bc.size() % 2 != 0 || be.size() != 2 * bc.size()) throw Error(bad + "beam arrays differ in length");
  for (size_t b = 0; b < bc.size() / 2; ++b) {
    const int a = bc[2 * b], c = bc[2 * b + 1];
    if (a < 0 || c <= a || c >= static_cast<int>(n)) throw Error(bad + "beam " + std::to_string(b) + " has bad cells");
    m.beam_cells.push_back({a, c});
    m.beam_edges.push_back({Vec2(be[4 * b], be[4 * b + 1]), Vec2(be[4 * b + 2], be[4 * b + 3])});
  }
  m.outline.outer = unflat(f.read<double>("/mesh/outline/outer"));
  for (int j = 0; f.exists("/mesh/outline/hole_" + std::to_string(j)); ++j)
    m.outline.holes.push_back(unflat(f.read<double>("/mesh/outline/hole_" + std::to_string(j))));
  // Region names: list the group's links.
  if (f.exists("/mesh/regions")) {
    h5::Handle g(H5Gopen2(f.id(), "/mesh/regions", H5P_DEFAULT));
    H5G_info_t info;
    H5Gget_info(g.id(), &info);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[1024];
      H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      const auto cells = f.read<std::int32_t>(std::string("/mesh/regions/") + name);
      for (int c : cells)
        if (c < 0 || c >= static_cast<int>(n)) throw Error(bad + "region '" + name + "' names a cell out of range");
      m.regions[name] = std::vector<int>(cells.begin(), cells.end());
    }
  }
  try {
    m.seed = std::stoull(f.attribute("/mesh", "seed"));
    m.lloyd_iterations = std::stoi(f.attribute("/mesh", "lloyd_iterations"));
    m.lloyd_final_move = std::stod(f.attribute("/mesh", "lloyd_final_move"));
  } catch (const std::exception&) {
    throw Error(bad + "missing or bad provenance attributes on /mesh");
  }
  return m;
}

}  // namespace ice
