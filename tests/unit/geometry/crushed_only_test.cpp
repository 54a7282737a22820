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
  CHECK_FALSE(find_crushed_only_witness(p, q.transformed(Mat3::Identity(), Vec3(0, 0, -0.3)), cut,
                                        bounding_sphere(p), bounding_sphere(q), none));
  CHECK(none.vertex == -1);
}

TEST_CASE("crushed-only witness: a corner in the crushed zone beside the cut needs a face of Q",
          "[geometry][crushed_only]") {
  // P the unit cube cut by x + z <= 1.2 (its edge at x = z = 1 crushed
  // off); Q a cube turned 45 degrees about y with its lower corner edge at
  // (1.05, y, 0.5): below the cut plane's height there, so no plane
  // parallel to the cut separates, but outside the cut half-space.
  const ConvexPolyhedron p = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Plane cut{Vec3(1, 0, 1).normalized(), 1.2 / std::sqrt(2.0)};
  const Mat3 turn = Eigen::AngleAxisd(pi / 4, Vec3::UnitY()).toRotationMatrix();
  const ConvexPolyhedron unit = ConvexPolyhedron::box(Vec3(-0.5, 0.2, -0.5), Vec3(0.5, 0.8, 0.5));
  // The turned cube's corner edge points at -x: place it at x = 0.95, z = 0.95 + a bit.
  const ConvexPolyhedron q = unit.transformed(turn, Vec3(0.95 + 0.5 * std::sqrt(2.0), 0.0, 0.3));
  REQUIRE(crushed_only(p, q, cut));
  CrushedOnlyWitness w;
  REQUIRE(find_crushed_only_witness(p, q, cut, bounding_sphere(p), bounding_sphere(q), w));
  CHECK(holds(p, q, cut, w));
  CHECK(w.lambda >= 0.0);
}

TEST_CASE("crushed-only witness: holds only where intersect_cut is empty and the bodies overlap",
          "[geometry][crushed_only]") {
  // Random prisms with a random cut through their overlap; a witness found
  // where the cut overlap is empty is checked against moved copies of Q:
  // wherever it still holds, intersect_cut must agree.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int found = 0, held = 0, failed = 0;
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
    INFO("trial " << trial);
    REQUIRE(crushed_only(p, q, cut));
    for (int move = 0; move < 8; ++move) {
      const double size = 0.02 * std::pow(10.0, -move % 4);  // 2 cm down to 20 um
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
  INFO(found << " witnesses, " << held << " held after a move, " << failed << " failed");
  CHECK(found > 100);
  CHECK(held > 4 * found);
  CHECK(failed > found / 10);
}
