// icemesh: mesh an ice sheet outline into convex prisms and the beam lattice
// (centroidal Voronoi tessellation), and report on mesh files.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "ice/mesh.hpp"
#include "ice/util/atomic_file.hpp"
#include "ice/version.hpp"

namespace {

struct Common {
  double thickness = 0.0;
  int elements = 0;
  double element_size = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::string> tags;
  double lloyd_tolerance = 1e-3;
  int lloyd_max_iterations = 5000;
  std::string output;
  bool quiet = false;
};

void add_common(CLI::App* c, Common& o) {
  c->add_option("--thickness", o.thickness, "Ice thickness h [m] (prisms span z = 0 .. h)")->required();
  auto* n = c->add_option("--elements", o.elements, "Exact number of elements (cells)");
  auto* l = c->add_option("--element-size", o.element_size,
                          "Target element size l = sqrt(mean cell area) [m]; gives N = round(area / l^2)");
  n->excludes(l);
  l->excludes(n);
  c->add_option("--seed", o.seed, "Seed of the random generators (same seed, same mesh)")->capture_default_str();
  c->add_option("--tag", o.tags,
                "Name a set of cells, NAME:PREDICATE on the cell centroid, e.g. 'far-end:x>17.2' (quote it for the shell) or "
                "'band:x>=1&x<2&y>0'; variables x, y, r [m], operators < <= > >=, '&' joins, keywords all, "
                "boundary, interior. Repeatable.");
  c->add_option("--lloyd-tolerance", o.lloyd_tolerance,
                "Stop Lloyd iterations when the largest generator move is below this fraction of l")
      ->capture_default_str();
  c->add_option("--lloyd-max-iterations", o.lloyd_max_iterations, "Limit on Lloyd iterations")->capture_default_str();
  c->add_option("-o,--output", o.output, "Mesh file to write (HDF5; an .xdmf sidecar is written beside it)")
      ->required();
  c->add_flag("-q,--quiet", o.quiet, "Print nothing on success");
}

int mesh(const ice::Outline& outline, const Common& c) {
  if (c.elements == 0 && c.element_size == 0.0) throw ice::Error("give --elements N or --element-size L");
  { ice::AtomicPath check(c.output); }  // fail before meshing if the output cannot be written
  ice::MeshOptions o;
  o.thickness = c.thickness;
  o.elements = c.elements;
  o.element_size = c.element_size;
  o.seed = c.seed;
  o.lloyd_tolerance = c.lloyd_tolerance;
  o.lloyd_max_iterations = c.lloyd_max_iterations;
  for (const auto& t : c.tags) {
    const auto colon = t.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == t.size())
      throw ice::Error("--tag '" + t + "' must be NAME:PREDICATE, e.g. far-end:x>17.2");
    const std::string name = t.substr(0, colon);
    if (name.find('/') != std::string::npos) throw ice::Error("--tag name '" + name + "' must not contain '/'");
    if (o.regions.count(name)) throw ice::Error("--tag name '" + name + "' is given twice");
    o.regions[name] = t.substr(colon + 1);
  }
  const ice::SheetMesh m = ice::make_sheet_mesh(outline, o);
  ice::write_mesh(c.output, m);
  const ice::MeshQuality q = ice::mesh_quality(m);
  const double l = q.element_size;
  const bool converged = m.lloyd_final_move < c.lloyd_tolerance * l;
  if (!converged)
    std::fprintf(stderr, "icemesh: warning: Lloyd iterations stopped at the limit %d before converging (final move %.3g l)\n",
                 m.lloyd_iterations, m.lloyd_final_move / l);
  if (!c.quiet) {
    std::printf("icemesh: wrote %s and %s\n", c.output.c_str(), ice::xdmf_path_for(c.output).c_str());
    std::printf("  %d elements, %d beams, %d boundary cells, l = %.5g m, Lloyd %d iterations (final move %.2g l)\n",
                q.cells, q.beams, q.boundary_cells, l, m.lloyd_iterations, m.lloyd_final_move / l);
    for (const auto& [name, cells] : m.regions) std::printf("  region %s: %zu cells\n", name.c_str(), cells.size());
  }
  return 0;
}

int info(const std::string& path) {
  const ice::SheetMesh m = ice::read_mesh(path);
  const ice::MeshQuality q = ice::mesh_quality(m);
  const double l = q.element_size;
  std::printf("%s\n", path.c_str());
  std::printf("  elements         %d (boundary cells %d)\n", q.cells, q.boundary_cells);
  std::printf("  beams            %d (Euler 3n - 3 - boundary + 3 holes = %d, %+.2f %%)\n", q.beams, q.expected_beams,
              q.expected_beams ? 100.0 * (q.beams - q.expected_beams) / q.expected_beams : 0.0);
  std::printf("  element size l   %.6g m (thickness h = %.6g m, l/h = %.3g)\n", l, m.thickness, l / m.thickness);
  std::printf("  cell area        min %.6g  mean %.6g  max %.6g m^2\n", q.area_min, q.area_mean, q.area_max);
  std::printf("  beam length L    min %.6g  mean %.6g  max %.6g m\n", q.beam_length_min, q.beam_length_mean,
              q.beam_length_max);
  std::printf("  shared edge b    min %.6g m\n", q.edge_min);
  std::printf("  smallest angle   %.2f deg\n", q.angle_min);
  std::printf("  aspect           mean %.3f  max %.3f (diameter / 2 x inner distance; hexagon 1.155)\n",
              q.aspect_mean, q.aspect_max);
  std::printf("  Lloyd            %d iterations, final move %.3g m = %.3g l\n", m.lloyd_iterations,
              m.lloyd_final_move, l > 0 ? m.lloyd_final_move / l : 0.0);
  std::printf("  seed             %llu\n", static_cast<unsigned long long>(m.seed));
  std::printf("  outline          %zu vertices, %zu holes\n", m.outline.outer.size(), m.outline.holes.size());
  for (const auto& [name, cells] : m.regions) std::printf("  region           %s: %zu cells\n", name.c_str(), cells.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "icemesh: mesh an ice sheet into convex prisms (centroidal Voronoi tessellation in plan, extruded through "
      "the thickness) joined by a beam lattice, one beam per pair of cells sharing an edge. SI units: metres.\n"
      "Examples:\n"
      "  icemesh rect --width 4.6 --length 17.5 --thickness 0.045 --elements 1422 --seed 1 --tag 'far-end:x>17.2' "
      "-o mesh.h5\n"
      "  icemesh ring --inner-radius 1 --outer-radius 6 --thickness 0.3 --element-size 0.25 -o ring.h5\n"
      "  icemesh info mesh.h5\n"
      "Plan coordinates: x along the sheet, y across (rect: x in [0, length], y in [-width/2, width/2]; disc and "
      "ring centred on the origin). Open the .xdmf beside the mesh in ParaView.",
      "icemesh"};
  app.require_subcommand(1);
  Common common;

  double width = 0, length = 0;
  auto* rect = app.add_subcommand("rect", "Rectangular sheet: x in [0, length], y in [-width/2, width/2]");
  rect->add_option("--width", width, "Sheet width across, in y [m]")->required();
  rect->add_option("--length", length, "Sheet length along x [m]")->required();
  add_common(rect, common);

  std::string polygon_file;
  auto* polygon = app.add_subcommand(
      "polygon", "Simple polygon sheet from a vertex file: CSV lines 'x,y' (optional header, '#' comments) or "
                 "JSON [[x,y],...] or {\"vertices\": [[x,y],...]}; either orientation");
  polygon->add_option("file", polygon_file, "Vertex file")->required();
  add_common(polygon, common);

  double radius = 0;
  int segments = 256;
  auto* disc = app.add_subcommand("disc", "Circular sheet centred on the origin (a regular polygon)");
  disc->add_option("--radius", radius, "Radius [m]")->required();
  disc->add_option("--segments", segments, "Polygon sides approximating the circle")->capture_default_str();
  add_common(disc, common);

  double inner = 0, outer = 0;
  auto* ring = app.add_subcommand(
      "ring", "Annular sheet centred on the origin (e.g. around a cone); cells cut by the hole are cut along a "
              "chord, so the meshed hole is a polygon inscribed in the given one");
  ring->add_option("--inner-radius", inner, "Hole radius [m]")->required();
  ring->add_option("--outer-radius", outer, "Outer radius [m]")->required();
  ring->add_option("--segments", segments, "Polygon sides approximating each circle")->capture_default_str();
  add_common(ring, common);

  std::string info_file;
  auto* inf = app.add_subcommand("info", "Print counts and quality of a mesh file");
  inf->add_option("file", info_file, "Mesh file (HDF5) written by icemesh")->required();

  app.set_version_flag("--version", std::string("icemesh ") + ice::code_version() + ", commit " + ice::code_commit());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "icemesh: error: %s (see icemesh --help)\n", e.what());
    return e.get_exit_code() != 0 ? e.get_exit_code() : 2;
  }
  try {
    if (*rect) return mesh(ice::rect_outline(width, length), common);
    if (*polygon) return mesh(ice::read_polygon_file(polygon_file), common);
    if (*disc) return mesh(ice::disc_outline(radius, segments), common);
    if (*ring) return mesh(ice::ring_outline(inner, outer, segments), common);
    if (*inf) return info(info_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "icemesh: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
