// SheetMesh geometry queries and the quality figures of `icemesh info`.
#include <algorithm>
#include <cmath>

#include "ice/mesh.hpp"
#include "mesh/cell_polygon.hpp"

namespace ice {

using namespace mesh_detail;

double SheetMesh::cell_area(int cell) const { return signed_area(cells.at(static_cast<size_t>(cell))); }
Vec2 SheetMesh::cell_centroid(int cell) const { return centroid(cells.at(static_cast<size_t>(cell))); }

double SheetMesh::element_size() const {
  if (cells.empty()) return 0.0;
  double a = 0.0;
  for (int i = 0; i < cell_count(); ++i) a += cell_area(i);
  return std::sqrt(a / cell_count());
}

BeamSection SheetMesh::beam_section(int beam) const {
  const auto& c = beam_cells.at(static_cast<size_t>(beam));
  const auto& e = beam_edges.at(static_cast<size_t>(beam));
  const double b = (e[1] - e[0]).norm();
  const double length = (cell_centroid(c[1]) - cell_centroid(c[0])).norm();
  return rectangular_section(b, thickness, length);
}

MeshQuality mesh_quality(const SheetMesh& m) {
  MeshQuality q;
  q.cells = m.cell_count();
  q.beams = m.beam_count();
  for (auto b : m.on_boundary) q.boundary_cells += b ? 1 : 0;
  q.element_size = m.element_size();
  q.expected_beams = 3 * q.cells - 3 - q.boundary_cells + 3 * static_cast<int>(m.outline.holes.size());
  if (q.cells == 0) return q;
  q.area_min = 1e300, q.area_max = 0, q.angle_min = 180;
  double area_sum = 0, aspect_sum = 0;
  for (int i = 0; i < q.cells; ++i) {
    const auto& v = m.cells[static_cast<size_t>(i)];
    const double a = m.cell_area(i);
    q.area_min = std::min(q.area_min, a), q.area_max = std::max(q.area_max, a);
    area_sum += a;
    const size_t n = v.size();
    const Vec2 c = m.cell_centroid(i);
    double diam = 0, inner = 1e300;
    for (size_t k = 0; k < n; ++k) {
      const Vec2 e0 = v[k] - v[(k + n - 1) % n], e1 = v[(k + 1) % n] - v[k];
      const double turn = std::atan2(cross(e0, e1), e0.dot(e1));
      q.angle_min = std::min(q.angle_min, 180.0 - turn * 180.0 / pi);
      for (size_t j = k + 1; j < n; ++j) diam = std::max(diam, (v[j] - v[k]).norm());
      if (e1.norm() > 0) inner = std::min(inner, std::abs(cross(e1, c - v[k])) / e1.norm());
    }
    const double aspect = inner > 0 ? diam / (2 * inner) : 1e300;
    aspect_sum += aspect;
    q.aspect_max = std::max(q.aspect_max, aspect);
  }
  q.area_mean = area_sum / q.cells;
  q.aspect_mean = aspect_sum / q.cells;
  if (q.beams > 0) {
    q.beam_length_min = q.edge_min = 1e300;
    double sum = 0;
    for (int b = 0; b < q.beams; ++b) {
      const BeamSection s = m.beam_section(b);
      q.beam_length_min = std::min(q.beam_length_min, s.length);
      q.beam_length_max = std::max(q.beam_length_max, s.length);
      q.edge_min = std::min(q.edge_min, s.width);
      sum += s.length;
    }
    q.beam_length_mean = sum / q.beams;
  }
  return q;
}

}  // namespace ice
