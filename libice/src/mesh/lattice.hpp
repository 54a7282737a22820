// From the clipped Voronoi cells of each generator to the mesh's elements
// and beam lattice: merge a generator's convex parts where their union stays
// convex, find shared edges by their labels, flag boundary cells, and
// rebuild the holes as meshed. Private to ice_mesh.
#pragma once
#include <array>
#include <vector>

#include "mesh/cell_polygon.hpp"

namespace ice::mesh_detail {

struct Lattice {
  std::vector<std::vector<Vec2>> cells;
  std::vector<int> cell_generator;
  std::vector<std::uint8_t> on_boundary;
  std::vector<std::array<int, 2>> beam_cells;
  std::vector<std::array<Vec2, 2>> beam_edges;
  std::vector<std::vector<Vec2>> holes;  // as meshed, clockwise (empty if a hole was not met)
};

// parts[g]: the convex parts of generator g's cell inside the region.
// Shared edges shorter than min_edge make no beam.
Lattice build_lattice(std::vector<std::vector<CellPolygon>> parts, double min_edge, int hole_count);

}  // namespace ice::mesh_detail
