// Mass properties against closed forms, and their transformation under
// rigid motions.
#include <catch2/catch.hpp>

#include "shapes.hpp"

using namespace ice;

namespace {

void check_close(const Mat3& a, const Mat3& b, double tol) {
  INFO("got\n" << a << "\nexpected\n" << b);
  CHECK((a - b).norm() <= tol * b.norm());
}

}  // namespace

TEST_CASE("box mass properties match closed form", "[geometry][mass]") {
  const double a = 1.3, b = 0.7, c = 0.25;
  const auto box = ConvexPolyhedron::box(Vec3(2.0, -1.0, 0.5), Vec3(2.0 + a, -1.0 + b, 0.5 + c));
  box.validate();
  const auto m = mass_properties(box);
  const double V = a * b * c;
  CHECK(m.volume == Approx(V).epsilon(1e-14));
  CHECK((m.centroid - Vec3(2.0 + a / 2, -1.0 + b / 2, 0.5 + c / 2)).norm() < 1e-14);
  const Mat3 I = (Vec3(b * b + c * c, a * a + c * c, a * a + b * b) * V / 12.0).asDiagonal();
  check_close(m.inertia, I, 1e-13);
}

TEST_CASE("hexagonal prism mass properties match closed form", "[geometry][mass]") {
  const double s = 0.4, h = 0.045;  // side (= circumradius) and thickness
  const auto plan = test::regular_polygon(6, s);
  const auto p = ConvexPolyhedron::prism(plan, -0.02, -0.02 + h);
  p.validate();
  const auto m = mass_properties(p);
  const double area = 1.5 * std::sqrt(3.0) * s * s;
  const double V = area * h;
  CHECK(m.volume == Approx(V).epsilon(1e-14));
  CHECK((m.centroid - Vec3(0, 0, -0.02 + h / 2)).norm() < 1e-15);
  // Regular hexagon: polar second moment of area 5 sqrt(3)/8 s^4, half of it
  // about each in-plane axis.
  const double J = 5.0 * std::sqrt(3.0) / 8.0 * std::pow(s, 4);
  const Mat3 I = Vec3(h * J / 2 + V * h * h / 12, h * J / 2 + V * h * h / 12, h * J).asDiagonal();
  check_close(m.inertia, I, 1e-13);
}

TEST_CASE("tetrahedron mass properties match closed form", "[geometry][mass]") {
  const std::vector<Vec3> pts = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const auto t = ConvexPolyhedron::from_points(pts);
  t.validate();
  REQUIRE(t.faces.size() == 4);
  const auto m = mass_properties(t);
  CHECK(m.volume == Approx(1.0 / 6.0).epsilon(1e-14));
  CHECK((m.centroid - Vec3::Constant(0.25)).norm() < 1e-15);
  Mat3 I = Mat3::Constant(1.0 / 480.0);
  I.diagonal().setConstant(1.0 / 80.0);
  check_close(m.inertia, I, 1e-13);
}

TEST_CASE("rotated and translated copies transform mass properties", "[geometry][mass]") {
  std::mt19937_64 rng(7);
  const auto hex = ConvexPolyhedron::prism(test::regular_polygon(6, 0.3, 0.2), 0.0, 0.1);
  const auto tet = ConvexPolyhedron::from_points(
      std::vector<Vec3>{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  const auto box = ConvexPolyhedron::box(Vec3(-1, -0.5, -0.2), Vec3(1, 0.5, 0.2));
  for (const auto* body : {&hex, &tet, &box}) {
    const auto m0 = mass_properties(*body);
    for (int k = 0; k < 5; ++k) {
      const Mat3 R = test::random_rotation(rng);
      const Vec3 t(17.0 * k, -3.0, 0.5);
      const auto moved = body->transformed(R, t);
      moved.validate();
      const auto m = mass_properties(moved);
      CHECK(m.volume == Approx(m0.volume).epsilon(1e-13));
      CHECK((m.centroid - (R * m0.centroid + t)).norm() < 1e-13 * (1 + t.norm()));
      check_close(m.inertia, R * m0.inertia * R.transpose(), 1e-11);
      for (size_t f = 0; f < moved.planes.size(); ++f)
        for (int v : moved.faces[f]) CHECK(std::abs(moved.planes[f].signed_distance(moved.vertices[v])) < 1e-13 * (1 + t.norm()));
    }
  }
}
