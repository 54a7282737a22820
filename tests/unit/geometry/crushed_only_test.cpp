// The crushed-only witness: whenever it holds, intersect_cut must be empty
// with the verdict `overlapping`; it must fail as soon as the cut overlap is
// not empty.
#include <catch2/catch.hpp>

#include "shapes.hpp"

using namespace ice;

namespace {

// What the witness claims, computed the long way.
bool crushed_only(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut) {
  UncutOverlap verdict = UncutOverlap::unknown;
  const Overlap o = intersect_cut(p, q, cut, true, bounding_sphere(p), bounding_sphere(q), verdict);
  return o.empty() && verdict == UncutOverlap::overlapping;
}

bool holds(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane& cut, const CrushedOnlyWitness& w) {
  return crushed_only_witness_holds(p, q, cut, bounding_sphere(p), bounding_sphere(q), w);
}

}  // namespace

TEST_CASE("crushed-only witness: a block resting in a crushed flat", "[geometry][crushed_only]") {
  // P the unit cube crushed down to z = 0.5; Q a box whose bottom (z = 0.6)
  // lies in the crushed layer: the cut's own normal separates them, by 0.1.
  const ConvexPolyhedron p = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Plane cut{Vec3::UnitZ(), 0.5};
  const ConvexPolyhedron q = ConvexPolyhedron::box(Vec3(0.2, 0.2, 0.6), Vec3(0.8, 0.8, 1.2));
  CrushedOnlyWitness w;
  REQUIRE(find_crushed_only_witness(p, q, cut, bounding_sphere(p), bounding_sphere(q), w));
  CHECK(holds(p, q, cut, w));
  CHECK(crushed_only(p, q, cut));
  for (const double dz : {-0.05, -0.0999}) {  // still above the cut
    const ConvexPolyhedron lower = q.transformed(Mat3::Identity(), Vec3(0, 0, dz));
    CHECK(holds(p, lower, cut, w));
  }
  for (const double dz : {-0.1001, -0.3}) {  // through the cut: elastic overlap
    const ConvexPolyhedron lower = q.transformed(Mat3::Identity(), Vec3(0, 0, dz));
    CHECK_FALSE(holds(p, lower, cut, w));
    CHECK_FALSE(intersect_cut(p, lower, cut, true).empty());
  }
  // Lifted clear of P: no longer overlapping at all.
  CHECK_FALSE(holds(p, q.transformed(Mat3::Identity(), Vec3(0, 0, 0.5)), cut, w));
  // Nothing to find when the cut overlap is not empty.
  CrushedOnlyWitness none;
  const ConvexPolyhedron pressed = q.transformed(Mat3::Identity(), Vec3(0, 0, -0.3));
  CHECK_FALSE(find_crushed_only_witness(p, pressed, cut, bounding_sphere(p), bounding_sphere(pressed), none));
  CHECK(none.vertex == -1);
}

TEST_CASE("crushed-only witness: a slab leaning into the crushed layer needs a face of Q and a multiplier",
          "[geometry][crushed_only]") {
  // P the unit cube crushed down to z = 0.5. Q a slab 0.15 thick tilted
  // down by 30 degrees towards +x, its near bottom edge at (0.9, y, 0.6) in
  // the crushed layer; it dips below z = 0.5 only beyond x = 1, outside P.
  // The cut's normal cannot separate (min over Q of z is 0.3); Q's bottom
  // face, inward normal n = (sin 30, 0, cos 30), does, with the bound
  // max over P of (n - lambda e_z).x + 0.5 lambda smallest at
  // lambda = cos 30 (where the lines of P's top and bottom vertices cross).
  const ConvexPolyhedron p = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Plane cut{Vec3::UnitZ(), 0.5};
  const double tilt = pi / 6;
  const Mat3 down = Eigen::AngleAxisd(tilt, Vec3::UnitY()).toRotationMatrix();  // +x to (cos, 0, -sin)
  const ConvexPolyhedron q =
      ConvexPolyhedron::box(Vec3(0, 0.2, 0), Vec3(0.6, 0.8, 0.15)).transformed(down, Vec3(0.9, 0, 0.6));
  REQUIRE(crushed_only(p, q, cut));
  CrushedOnlyWitness w;
  REQUIRE(find_crushed_only_witness(p, q, cut, bounding_sphere(p), bounding_sphere(q), w));
  CHECK(holds(p, q, cut, w));
  CHECK((w.normal - Vec3(std::sin(tilt), 0, std::cos(tilt))).norm() < 1e-12);
  CHECK(w.lambda == Approx(std::cos(tilt)).epsilon(1e-12));
  // Pushed 0.05 down, the bottom edge over x = 1 (then at z = 0.49) is through the cut.
  const ConvexPolyhedron lower = q.transformed(Mat3::Identity(), Vec3(0, 0, -0.05));
  CHECK_FALSE(holds(p, lower, cut, w));
  CHECK_FALSE(intersect_cut(p, lower, cut, true).empty());
}

TEST_CASE("crushed-only witness: holds only where intersect_cut is empty and the bodies overlap",
          "[geometry][crushed_only]") {
  // Random prisms with a random cut through their overlap; a witness found
  // where the cut overlap is empty is checked against moved copies of Q:
  // wherever it still holds, intersect_cut must agree.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int found = 0, by_face = 0, held = 0, failed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const ConvexPolyhedron p = test::random_prism(rng, Vec3::Zero(), 0.0);
    const ConvexPolyhedron q = test::random_prism(rng, Vec3::Zero(), 0.6 + 0.6 * std::abs(u(rng)));
    const Overlap full = intersect(p, q);
    if (full.empty()) continue;
    Plane cut;
    cut.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    cut.offset = cut.normal.dot(full.centroid) - 0.3 * std::abs(u(rng));
    CrushedOnlyWitness w;
    if (!find_crushed_only_witness(p, q, cut, bounding_sphere(p), bounding_sphere(q), w)) continue;
    ++found;
    by_face += (w.normal - cut.normal).norm() > 1e-9;  // a face of Q, not the cut, separates
    INFO("trial " << trial);
    REQUIRE(crushed_only(p, q, cut));
    for (int move = 0; move < 8; ++move) {
      const double size = 0.02 * std::pow(10.0, -(move % 4));  // 2 cm down to 20 um
      const Mat3 R = Eigen::AngleAxisd(size * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
      const ConvexPolyhedron moved = q.transformed(R, size * Vec3(u(rng), u(rng), u(rng)));
      if (holds(p, moved, cut, w)) {
        ++held;
        CHECK(crushed_only(p, moved, cut));
      } else {
        ++failed;
      }
    }
  }
  INFO(found << " witnesses (" << by_face << " by a face of Q), " << held << " held after a move, " << failed
              << " failed");
  CHECK(found > 100);
  CHECK(by_face > found / 10);
  CHECK(held > 4 * found);
  CHECK(failed > found / 10);
}
