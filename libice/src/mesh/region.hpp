// The sheet outline prepared for clipping Voronoi cells: the outer polygon
// split into convex pieces (one piece when it is convex already) and convex
// holes, with a bucket grid of boundary segments so that interior cells are
// recognised without any clipping. Private to ice_mesh.
#pragma once
#include <vector>

#include "ice/mesh.hpp"
#include "mesh/cell_polygon.hpp"

namespace ice::mesh_detail {

struct ConvexPiece {
  std::vector<Vec2> v;  // counter-clockwise
  std::vector<ClipLine> lines;
  Box box;
};

struct HoleShape {
  std::vector<Vec2> ccw;  // the hole polygon, counter-clockwise
  std::vector<ClipLine> lines;  // keep_left = inside the hole
  Box box;
};

class Region {
 public:
  explicit Region(const Outline& outline);

  double area() const { return area_; }
  const Box& box() const { return box_; }
  bool contains(const Vec2& p) const;
  bool outer_is_convex() const { return pieces_.size() == 1; }
  int piece_count() const { return static_cast<int>(pieces_.size()); }

  // The convex parts of cell ∩ region: one per convex piece of the outline
  // the cell overlaps; cells cut by a hole are cut along the chord between
  // the two points where their boundary crosses the hole boundary (the hole
  // becomes the polygon inscribed through those points). Throws ice::Error
  // when a cell meets a hole more than once (elements too large for the hole).
  std::vector<CellPolygon> clip_cell(const CellPolygon& cell) const;
  // False when no boundary segment comes near the box: a cell with this box
  // lies wholly inside one convex piece and needs no clipping.
  bool near_boundary(const Box& b) const;

  // Area and centroid of (convex polygon) ∩ region with the given holes, for any
  // position of the polygon (no shortcuts).
  AreaMoment overlap(const std::vector<Vec2>& convex_ccw) const;

 private:
  struct Segment {
    Box box;
    int piece = -1, line = -1;  // an edge of a convex piece
    int hole = -1;              // or of a hole
  };
  std::vector<int> candidates(const Box& b) const;
  // Calls visit(segment) for every boundary segment whose box overlaps b
  // (a segment spanning buckets may come more than once) until visit
  // returns false; returns false if it was stopped.
  template <class Visit>
  bool for_each_segment_near(const Box& b, Visit&& visit) const;
  bool cut_by_hole(CellPolygon& poly, int hole) const;

  std::vector<Vec2> outer_;
  std::vector<ConvexPiece> pieces_;
  std::vector<HoleShape> holes_;
  std::vector<Segment> segments_;
  Box box_;
  double area_ = 0.0;
  int grid_ = 1;
  Vec2 cell_size_ = Vec2::Ones();
  std::vector<std::vector<int>> buckets_;
};

// Convex decomposition of a simple counter-clockwise polygon (CGAL).
std::vector<std::vector<Vec2>> convex_partition(const std::vector<Vec2>& ccw);

}  // namespace ice::mesh_detail
