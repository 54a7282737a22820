// Ice sheet meshes: centroidal Voronoi tessellation of a plan outline into
// convex cells (one prism each) and the beam lattice joining cells that share
// an edge (PHYSICS.md section 1). Coordinates in plan: x along the sheet,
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
  int lloyd_max_iterations = 500;
};

// Beam section from the shared face, a b x h rectangle (PHYSICS.md section 1).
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
  Outline outline;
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

  double element_size() const;    // sqrt(mean cell area)
  Vec2 cell_centroid(int cell) const;
  double cell_area(int cell) const;
  BeamSection beam_section(int beam) const;
};

Outline rect_outline(double width, double length);  // x in [0, length], y in [-width/2, width/2]
Outline disc_outline(double radius, int segments = 256);
Outline ring_outline(double inner_radius, double outer_radius, int segments = 256);

SheetMesh make_sheet_mesh(const Outline& outline, const MeshOptions& options);

void write_mesh(const std::string& path, const SheetMesh& mesh);  // HDF5 + .xdmf sidecar, atomically
SheetMesh read_mesh(const std::string& path);

}  // namespace ice
