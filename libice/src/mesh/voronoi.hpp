// Voronoi cells of a point set from CGAL's Delaunay triangulation: each
// cell is the polygon of the circumcentres of the triangles around its
// generator, edges labelled by the neighbouring generator. Far dummy points
// around the set keep every real cell bounded. Private to ice_mesh (CGAL
// stays inside voronoi.cpp).
#pragma once
#include <memory>
#include <vector>

#include "mesh/cell_polygon.hpp"

namespace ice::mesh_detail {

class VoronoiDiagram {
 public:
  // `extent` is the region's bounding box: the dummies sit far enough
  // outside it that the cells agree with the true Voronoi cells inside it.
  explicit VoronoiDiagram(const Box& extent);
  ~VoronoiDiagram();
  VoronoiDiagram(const VoronoiDiagram&) = delete;
  VoronoiDiagram& operator=(const VoronoiDiagram&) = delete;

  // Triangulates the generators. The insertion order (a Hilbert sort) is
  // computed on the first call and kept while the count stays the same:
  // Lloyd moves are small, so the order stays good and sorting is saved.
  void build(const std::vector<Vec2>& generators);
  // Generator i's cell, counter-clockwise, into `out` (reused storage).
  // Safe to call from several threads at once.
  void cell(int i, CellPolygon& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ice::mesh_detail
