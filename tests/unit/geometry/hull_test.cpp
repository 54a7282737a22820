// Convex hull: face merging, redundant points, degenerate input.
#include <catch2/catch.hpp>

#include "shapes.hpp"

using namespace ice;

TEST_CASE("hull of a box with redundant points has 8 vertices and 6 quadrilateral faces", "[geometry][hull]") {
  std::vector<Vec3> pts;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Interior and face-centre points first, so the incremental hull meets
  // them before the corners make them redundant.
  for (int i = 0; i < 20; ++i) pts.emplace_back(0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng));
  pts.emplace_back(0.5, 0.5, 0.0);
  pts.emplace_back(0.5, 0.0, 0.5);
  pts.emplace_back(1.0, 0.5, 0.5);
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  pts.emplace_back(0.5, 0.0, 0.0);  // mid-edge
  pts.emplace_back(1.0, 1.0, 1.0);  // duplicate corner
  pts.emplace_back(1.0, 1.0, 1.0 + 1e-15);  // corner within rounding
  pts.emplace_back(0.3, 0.7, 1.0 - 1e-14);  // on the top face within tolerance
  const auto h = ConvexPolyhedron::from_points(pts);
  h.validate();
  CHECK(h.vertices.size() == 8);
  REQUIRE(h.faces.size() == 6);
  for (const auto& f : h.faces) CHECK(f.size() == 4);
  const auto m = mass_properties(h);
  CHECK(m.volume == Approx(1.0).epsilon(1e-13));
  CHECK((m.centroid - Vec3::Constant(0.5)).norm() < 1e-13);
}

TEST_CASE("hull of a rotated hexagonal prism's vertices recovers its 8 faces", "[geometry][hull]") {
  std::mt19937_64 rng(4);
  const auto p = ConvexPolyhedron::prism(test::regular_polygon(6, 0.1), -0.0225, 0.0225)
                     .transformed(test::random_rotation(rng), Vec3(12.0, -3.0, 0.01));
  const auto h = ConvexPolyhedron::from_points(p.vertices);
  h.validate();
  CHECK(h.vertices.size() == 12);
  REQUIRE(h.faces.size() == 8);
  int hexagons = 0;
  for (const auto& f : h.faces) hexagons += f.size() == 6;
  CHECK(hexagons == 2);
  const auto mh = mass_properties(h), mp = mass_properties(p);
  CHECK(mh.volume == Approx(mp.volume).epsilon(1e-12));
  CHECK((mh.centroid - mp.centroid).norm() < 1e-12);
  CHECK((mh.inertia - mp.inertia).norm() < 1e-10 * mp.inertia.norm());
  // The hull intersects like the prism.
  const auto other = p.transformed(Mat3::Identity(), Vec3(0.05, 0.02, 0.01));
  CHECK(intersect(h, other).volume == Approx(intersect(p, other).volume).epsilon(1e-11));
}

TEST_CASE("degenerate point sets are rejected with a clear message", "[geometry][hull]") {
  using Catch::Matchers::Contains;
  const std::vector<Vec3> few = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  CHECK_THROWS_WITH(ConvexPolyhedron::from_points(few), Contains("at least 4"));
  const std::vector<Vec3> same(5, Vec3(1, 2, 3));
  CHECK_THROWS_WITH(ConvexPolyhedron::from_points(same), Contains("coincide"));
  const std::vector<Vec3> line = {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3)};
  CHECK_THROWS_WITH(ConvexPolyhedron::from_points(line), Contains("collinear"));
  const std::vector<Vec3> bad = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, NAN)};
  CHECK_THROWS_WITH(ConvexPolyhedron::from_points(bad), Contains("not finite"));
}
