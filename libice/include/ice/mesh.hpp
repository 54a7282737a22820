// Ice sheet meshes: centroidal Voronoi tessellation of a plan outline into
// convex cells (one prism each) and the beam lattice joining cells that share
// an edge (docs/theory.md, "Mesh and beam lattice"). Coordinates in plan: x along the sheet,
// y across; cells are extruded from z = 0 to z = thickness (the case places
// the sheet at its floating draft).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ice/types.hpp"

namespace ice {

struct Outline {
  std::vector<Vec2> outer;               // simple polygon, counter-clockwise
  std::vector<std::vector<Vec2>> holes;  // clockwise; a ring has one
};

struct MeshOptions {
  double thickness = 0.045;   // h [m]
  double element_size = 0.0;  // target l = sqrt(mean cell area) [m]; 0: use elements
  int elements = 0;           // exact number of cells; 0: use element_size
  std::uint64_t seed = 1;     // random generators
  double lloyd_tolerance = 1e-3;  // stop when max generator move < tol * l
  int lloyd_max_iterations = 5000;
  // Named cell sets to tag: name -> predicate on the cell centroid, in the
  // language of select_cells (e.g. {"far-end", "x>17.2"}).
  std::map<std::string, std::string> regions;
};

// Beam section from the shared face, a b x h rectangle (docs/theory.md, "Mesh and beam lattice").
struct BeamSection {
  double width = 0.0;      // b: shared edge length [m]
  double height = 0.0;     // h: thickness [m]
  double length = 0.0;     // L: centroid distance [m]
  double area = 0.0;       // A = b h [m^2]
  double i_out = 0.0;      // I about the in-plane axis (bending out of the sheet plane) = b h^3/12 [m^4]
  double i_in = 0.0;       // I about the vertical axis (in-plane bending) = h b^3/12 [m^4]
  double torsion_j = 0.0;  // Saint-Venant torsion constant of the rectangle [m^4]
  double kappa = 5.0 / 6.0;
};
BeamSection rectangular_section(double b, double h, double length);

struct SheetMesh {
  double thickness = 0.0;
  Outline outline;  // the outline actually meshed (holes: the inscribed polygon, see make_sheet_mesh)
  std::vector<std::vector<Vec2>> cells;  // convex, counter-clockwise
  std::vector<Vec2> generators;          // CVT generators (converged)
  std::vector<std::uint8_t> on_boundary; // 1 if the cell touches the outline
  // Beam lattice: cell pairs (a < b, sorted) sharing an edge, and the shared edge.
  std::vector<std::array<int, 2>> beam_cells;
  std::vector<std::array<Vec2, 2>> beam_edges;
  std::map<std::string, std::vector<int>> regions;  // named cell sets (sorted)

  // Provenance and quality, filled by the mesher.
  std::uint64_t seed = 0;
  int lloyd_iterations = 0;
  double lloyd_final_move = 0.0;  // max generator move of the last iteration [m]
  // Generator of each cell: cells[i] is (part of) generator cell_generator[i]'s
  // Voronoi cell. The identity except on non-convex outlines, where a cell
  // that cannot stay convex is split (see make_sheet_mesh).
  std::vector<int> cell_generator;

  double element_size() const;    // sqrt(mean cell area)
  Vec2 cell_centroid(int cell) const;
  double cell_area(int cell) const;
  BeamSection beam_section(int beam) const;
  int cell_count() const { return static_cast<int>(cells.size()); }
  int beam_count() const { return static_cast<int>(beam_cells.size()); }
};

Outline rect_outline(double width, double length);  // x in [0, length], y in [-width/2, width/2]
Outline disc_outline(double radius, int segments = 256);  // centred on the origin
Outline ring_outline(double inner_radius, double outer_radius, int segments = 256);  // centred on the origin
// A simple polygon from its vertices in either orientation (made counter-clockwise).
Outline polygon_outline(std::vector<Vec2> vertices);
// Polygon vertices from a file: CSV ("x,y" per line, '#' comments, an
// optional header line) or JSON ([[x,y],...] or {"vertices": [[x,y],...]}).
Outline read_polygon_file(const std::string& path);
// Throws ice::Error naming the problem: too few vertices, non-finite or
// repeated vertices, self-intersection, zero area, holes not convex or not
// strictly inside the outer polygon.
void validate_outline(const Outline& outline);
double outline_area(const Outline& outline);  // outer minus holes [m^2]

// Memory [bytes] generating a sheet of this many elements takes (measured:
// 21 MB at 4 000 elements, 65 MB at 36 709; estimated with a margin as
// 16 MB + 1.6 kB per element). make_sheet_mesh refuses a sheet whose
// estimate exceeds the machine's memory, before it takes any.
double mesh_memory_estimate(double elements);

// Centroidal Voronoi tessellation (docs/theory.md, "Mesh and beam lattice"):
//  - n = options.elements, or round(area / element_size^2) generators drawn
//    uniformly in the outline from options.seed (std::mt19937_64, own mapping
//    to [0, 1), so the bits are portable);
//  - Lloyd iterations (generator -> centroid of its clipped cell) until the
//    largest move is below lloyd_tolerance * l, l = sqrt(area / n);
//  - cells clipped to the outline. Convex outlines give exactly n convex
//    cells. A non-convex outer polygon is cut into convex pieces and a cell
//    spanning pieces is split where the union would not be convex: a cell
//    around a reflex corner is cut in two through the corner, in the
//    direction that leaves the larger smaller half. The generator count is
//    then lowered and the CVT redone until the cell count is n (an error
//    after 8 tries with options.elements; accepted with element_size).
//    A cell cut by a (convex) hole is cut along the chord
//    between the two points where its boundary meets the hole, so the meshed
//    hole is the polygon inscribed through those points (stored in
//    SheetMesh::outline);
//  - beams: every pair of cells sharing an edge longer than 1e-6 l.
// Throws ice::Error on bad input (sizes <= 0, n < 2, thickness not smaller
// than the sheet, invalid outline, bad region predicate).
SheetMesh make_sheet_mesh(const Outline& outline, const MeshOptions& options);

// Cells whose centroid satisfies a predicate, sorted. The predicate is
//   clause ('&' clause)*        all clauses must hold
//   clause = var op number | "all" | "boundary" | "interior"
//   var    = x | y | r          (r = distance from the origin in plan) [m]
//   op     = < | <= | > | >=
// e.g. "x>17.2", "x>=1 & x<2 & y>0", "boundary & x<0.1", "r<=3.5".
// Spaces are ignored; "&&" is accepted for '&'. Throws ice::Error naming
// the bad part of a malformed predicate.
std::vector<int> select_cells(const SheetMesh& mesh, const std::string& predicate);

// Quality figures printed by `icemesh info`.
struct MeshQuality {
  int cells = 0, beams = 0, boundary_cells = 0;
  double element_size = 0.0;              // l [m]
  double area_min = 0.0, area_mean = 0.0, area_max = 0.0;            // [m^2]
  double beam_length_min = 0.0, beam_length_mean = 0.0, beam_length_max = 0.0;  // L [m]
  double edge_min = 0.0;                  // shortest shared edge b [m]
  double angle_min = 0.0;                 // smallest interior cell angle [degrees]
  double aspect_mean = 0.0, aspect_max = 0.0;  // cell diameter / (2 x min centroid-edge distance); 1.15 for a regular hexagon
  int expected_beams = 0;                 // 3 n - 3 - boundary cells + 3 holes (Euler, all Voronoi vertices of degree 3)
};
MeshQuality mesh_quality(const SheetMesh& mesh);

void write_mesh(const std::string& path, const SheetMesh& mesh);  // HDF5 + .xdmf sidecar, atomically
SheetMesh read_mesh(const std::string& path);
std::string xdmf_path_for(const std::string& h5_path);  // mesh.h5 -> mesh.xdmf

}  // namespace ice
