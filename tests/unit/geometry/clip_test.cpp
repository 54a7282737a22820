// Half-space clipping against closed forms; clip() and clipped_volume()
// agree with each other.
#include <catch2/catch.hpp>

#include "shapes.hpp"

using namespace ice;

namespace {

Plane plane(const Vec3& n, double offset) { return {n.normalized(), offset / n.norm()}; }

void check_clip(const ConvexPolyhedron& p, const Plane& h, double V, const Vec3& c, double cut_area) {
  const auto cv = clipped_volume(p, h);
  CHECK(cv.volume == Approx(V).epsilon(1e-12));
  CHECK((cv.centroid - c).norm() < 1e-12);
  CHECK(cv.cut_area == Approx(cut_area).epsilon(1e-12));
  const auto q = clip(p, h);
  q.validate();
  const auto m = mass_properties(q);
  CHECK(m.volume == Approx(V).epsilon(1e-12));
  CHECK((m.centroid - c).norm() < 1e-12);
}

}  // namespace

TEST_CASE("clipping a unit box matches closed forms", "[geometry][clip]") {
  const auto box = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  SECTION("horizontal cut") { check_clip(box, plane(Vec3::UnitZ(), 0.3), 0.3, Vec3(0.5, 0.5, 0.15), 1.0); }
  SECTION("corner tetrahedron x+y+z <= 1") {
    check_clip(box, plane(Vec3(1, 1, 1), 1.0), 1.0 / 6.0, Vec3::Constant(0.25), std::sqrt(3.0) / 2.0);
  }
  SECTION("diagonal wedge x+y <= 1") {
    check_clip(box, plane(Vec3(1, 1, 0), 1.0), 0.5, Vec3(1.0 / 3, 1.0 / 3, 0.5), std::sqrt(2.0));
  }
  SECTION("cut through a vertex and an edge: x+y+z <= 2 leaves all but a corner") {
    check_clip(box, plane(Vec3(1, 1, 1), 2.0), 5.0 / 6.0, (Vec3::Constant(0.5) - Vec3::Constant(0.75) / 6.0) / (5.0 / 6.0),
               std::sqrt(3.0) / 2.0);
  }
}

TEST_CASE("clipping fast paths: wholly inside, wholly outside, touching", "[geometry][clip]") {
  const auto box = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 2, 3));
  const auto inside = clipped_volume(box, plane(Vec3::UnitZ(), 5.0));
  CHECK(inside.volume == Approx(6.0).epsilon(1e-14));
  CHECK((inside.centroid - Vec3(0.5, 1.0, 1.5)).norm() < 1e-14);
  CHECK(inside.cut_area == 0.0);
  CHECK(clip(box, plane(Vec3::UnitZ(), 5.0)).vertices.size() == 8);
  const auto outside = clipped_volume(box, plane(Vec3::UnitZ(), -1.0));
  CHECK(outside.volume == 0.0);
  CHECK(clip(box, plane(Vec3::UnitZ(), -1.0)).empty());
  const auto touching = clipped_volume(box, plane(Vec3::UnitZ(), 0.0));  // the bottom face lies on the plane
  CHECK(touching.volume == 0.0);
  CHECK(clip(box, plane(Vec3::UnitZ(), 0.0)).empty());
  const auto top = clipped_volume(box, plane(Vec3::UnitZ(), 3.0));
  CHECK(top.volume == Approx(6.0).epsilon(1e-14));
}

TEST_CASE("floating rotated hexagonal prism: draft, submerged centroid and waterplane area", "[geometry][clip]") {
  // A prism tilted about x by a small angle, cut by the water surface z = 0.
  const double s = 0.3, h = 0.05, draft = 0.02;
  const auto hex = ConvexPolyhedron::prism(test::regular_polygon(6, s), -draft, h - draft);
  const double area = 1.5 * std::sqrt(3.0) * s * s;
  const Plane water{Vec3::UnitZ(), 0.0};
  const auto cv = clipped_volume(hex.transformed(Mat3::Identity(), Vec3(12.0, 3.0, 0.0)), water);
  CHECK(cv.volume == Approx(area * draft).epsilon(1e-12));
  CHECK((cv.centroid - Vec3(12.0, 3.0, -draft / 2)).norm() < 1e-12);
  CHECK(cv.cut_area == Approx(area).epsilon(1e-12));
  // Rotation about the vertical axis changes nothing.
  const Mat3 Rz = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix();
  const auto cz = clipped_volume(hex.transformed(Rz, Vec3(1, 2, 0)), water);
  CHECK(cz.volume == Approx(area * draft).epsilon(1e-12));
  CHECK(cz.cut_area == Approx(area).epsilon(1e-12));
  // Tilted by a small angle about x through the waterline centre: a prism
  // whose every side wall crosses the plane keeps its submerged volume
  // (the wedges cancel) and the waterplane area grows by 1/cos(angle).
  const double a = 0.05;
  const Mat3 Rx = Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
  const auto ct = clipped_volume(hex.transformed(Rx, Vec3::Zero()), water);
  CHECK(ct.cut_area == Approx(area / std::cos(a)).epsilon(1e-12));
  CHECK(ct.volume == Approx(area * draft).epsilon(1e-12));
  const auto q = clip(hex.transformed(Rx, Vec3::Zero()), water);
  q.validate();
  const auto m = mass_properties(q);
  CHECK(m.volume == Approx(ct.volume).epsilon(1e-12));
  CHECK((m.centroid - ct.centroid).norm() < 1e-12);
}

TEST_CASE("clip and clipped_volume agree on random prisms and planes", "[geometry][clip]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const auto p = test::random_prism(rng, Vec3::Zero(), 0.1);
    const Plane h = plane(Vec3(u(rng), u(rng), u(rng)), 0.2 * u(rng));
    const auto cv = clipped_volume(p, h);
    const auto q = clip(p, h);
    if (q.empty()) {
      CHECK(cv.volume == 0.0);
      continue;
    }
    q.validate();
    const auto m = mass_properties(q);
    CHECK(cv.volume == Approx(m.volume).epsilon(1e-12));
    CHECK((cv.centroid - m.centroid).norm() < 1e-12);
    // The complementary half-space gives the rest of the body.
    const auto rest = clipped_volume(p, Plane{-h.normal, -h.offset});
    CHECK(cv.volume + rest.volume == Approx(mass_properties(p).volume).epsilon(1e-12));
    CHECK(cv.cut_area == Approx(rest.cut_area).epsilon(1e-10));
  }
}
