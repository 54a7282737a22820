// Structure shape builders: closed-form volumes and the orientation of the
// surface the ice meets.
#include <catch2/catch.hpp>
#include <cmath>

#include "ice/structures.hpp"

using namespace ice;

TEST_CASE("inclined plane: slab volume, sloping face normal and waterline") {
  InclinedPlane p;
  p.angle = 50.0 * pi / 180.0;
  p.width = 4.6;
  p.waterline_x = 0.3;
  p.bottom_z = -0.4;
  p.top_z = 1.2;
  p.thickness = 0.25;
  const ConvexPolyhedron s = inclined_plane_shape(p);
  s.validate();
  const double slope_length = (p.top_z - p.bottom_z) / std::sin(p.angle);
  CHECK(mass_properties(s).volume == Approx(p.width * slope_length * p.thickness).epsilon(1e-12));
  const Vec3 n(std::sin(p.angle), 0.0, std::cos(p.angle));
  bool found = false;
  for (const Plane& q : s.planes)
    if ((q.normal - n).norm() < 1e-12) {
      found = true;
      CHECK(q.signed_distance(Vec3(p.waterline_x, 0.0, p.waterline_z)) == Approx(0.0).margin(1e-12));
    }
  CHECK(found);
  p.angle = 0.0;
  CHECK_THROWS_AS(inclined_plane_shape(p), Error);
}

TEST_CASE("wall and cone shapes") {
  Wall w;
  const ConvexPolyhedron ws = wall_shape(w);
  CHECK(mass_properties(ws).volume == Approx(w.width * w.thickness * (w.top_z - w.bottom_z)).epsilon(1e-12));
  for (bool up : {true, false}) {
    Cone c;
    c.upward_breaking = up;
    c.sides = 16;
    c.angle = 60.0 * pi / 180.0;
    c.waterline_radius = 2.0;
    c.bottom_z = -1.0, c.top_z = 0.5;
    const ConvexPolyhedron cs = cone_shape(c);
    cs.validate();
    const double sgn = up ? -1.0 : 1.0;
    const double r0 = 2.0 + sgn * (c.bottom_z) / std::tan(c.angle), r1 = 2.0 + sgn * c.top_z / std::tan(c.angle);
    auto area = [&](double r) { return c.sides * r * r * std::tan(pi / c.sides); };
    const double h = c.top_z - c.bottom_z;
    const double v = h / 3.0 * (area(r0) + area(r1) + std::sqrt(area(r0) * area(r1)));
    CHECK(mass_properties(cs).volume == Approx(v).epsilon(1e-12));
    // The side facing +x (the ice) slopes at the cone angle.
    bool found = false;
    for (const Plane& q : cs.planes)
      if (q.normal.x() > 0.99 * std::sin(c.angle) && std::abs(q.normal.y()) < 1e-12) {
        found = true;
        CHECK(std::abs(q.normal.z()) == Approx(std::cos(c.angle)).epsilon(1e-12));
        CHECK((q.normal.z() > 0) == up);
      }
    CHECK(found);
  }
  Cone bad;
  bad.waterline_radius = 0.1;
  bad.angle = 10.0 * pi / 180.0;
  CHECK_THROWS_AS(cone_shape(bad), Error);
}
