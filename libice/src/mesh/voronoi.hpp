// Voronoi cells of a point set from CGAL's Delaunay triangulation: each
// cell is the polygon of the circumcentres of the triangles around its
// generator, edges labelled by the neighbouring generator. Far dummy points
// around the set keep every real cell bounded. Private to ice_mesh.
#pragma once
#include <vector>

#include "mesh/cell_polygon.hpp"

namespace ice::mesh_detail {

// cells[i] is generator i's Voronoi cell (counter-clockwise). `extent` is
// the region's bounding box: the dummies sit far enough outside it that
// the cells agree with the true Voronoi cells inside it.
std::vector<CellPolygon> voronoi_cells(const std::vector<Vec2>& generators, const Box& extent);

}  // namespace ice::mesh_detail
