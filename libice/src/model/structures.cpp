// Structure shapes (ice/structures.hpp).
#include "ice/structures.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace ice {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

}  // namespace

ConvexPolyhedron inclined_plane_shape(const InclinedPlane& p) {
  require(p.angle > 0.0 && p.angle <= 0.5 * pi, "inclined plane: angle must be in (0, 90] degrees");
  require(p.width > 0.0, "inclined plane: width must be positive");
  require(p.thickness > 0.0, "inclined plane: thickness must be positive");
  require(p.top_z > p.bottom_z, "inclined plane: top_z must be above bottom_z");
  const double c = std::cos(p.angle), s = std::sin(p.angle);
  const Vec3 n(s, 0.0, c);                 // outward normal of the sloping face
  const Vec3 up_slope(-c, 0.0, s);         // along the surface, upwards
  const double s0 = (p.bottom_z - p.waterline_z) / s, s1 = (p.top_z - p.waterline_z) / s;
  std::vector<Vec3> pts;
  for (double y : {p.center_y - 0.5 * p.width, p.center_y + 0.5 * p.width})
    for (double t : {s0, s1})
      for (double back : {0.0, p.thickness}) {
        const Vec3 q = Vec3(p.waterline_x, y, p.waterline_z) + t * up_slope - back * n;
        pts.push_back(q);
      }
  return ConvexPolyhedron::from_points(pts);
}

ConvexPolyhedron wall_shape(const Wall& p) {
  require(p.width > 0.0, "wall: width must be positive");
  require(p.thickness > 0.0, "wall: thickness must be positive");
  require(p.top_z > p.bottom_z, "wall: top_z must be above bottom_z");
  return ConvexPolyhedron::box(Vec3(p.face_x - p.thickness, p.center_y - 0.5 * p.width, p.bottom_z),
                               Vec3(p.face_x, p.center_y + 0.5 * p.width, p.top_z));
}

ConvexPolyhedron cone_shape(const Cone& p) {
  require(p.angle > 0.0 && p.angle < 0.5 * pi, "cone: angle must be in (0, 90) degrees");
  require(p.sides >= 3, "cone: needs at least 3 sides");
  require(p.waterline_radius > 0.0, "cone: waterline_radius must be positive");
  require(p.top_z > p.bottom_z, "cone: top_z must be above bottom_z");
  const double sign = p.upward_breaking ? -1.0 : 1.0;
  auto radius = [&](double z) { return p.waterline_radius + sign * (z - p.waterline_z) / std::tan(p.angle); };
  const double r0 = radius(p.bottom_z), r1 = radius(p.top_z);
  require(r0 > 0.0 && r1 > 0.0, "cone: the radius becomes zero between bottom_z and top_z (lower the slope or the height)");
  // Section polygon with side mid-points at radius r: vertices at r / cos(pi/n).
  const double k = 1.0 / std::cos(pi / p.sides);
  std::vector<Vec3> pts;
  for (int i = 0; i < p.sides; ++i) {
    const double phi = 2.0 * pi * (i + 0.5) / p.sides;
    for (auto [z, r] : {std::pair{p.bottom_z, r0}, std::pair{p.top_z, r1}})
      pts.emplace_back(p.center_x + k * r * std::cos(phi), p.center_y + k * r * std::sin(phi), z);
  }
  return ConvexPolyhedron::from_points(pts);
}

}  // namespace ice
