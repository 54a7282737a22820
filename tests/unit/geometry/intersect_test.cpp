// Intersection of convex polyhedra against closed forms, the area vector
// against a finite-difference gradient of the volume (and the area moment in
// a turn), symmetry, degenerate inputs and determinism.
#include <catch2/catch.hpp>
#include <cstring>

#include "shapes.hpp"

using namespace ice;

namespace {

bool finite(const Overlap& o) {
  return std::isfinite(o.volume) && o.centroid.allFinite() && o.area_vector_a.allFinite() && std::isfinite(o.area);
}

bool same_bits(const Overlap& a, const Overlap& b) {
  return std::memcmp(&a.volume, &b.volume, sizeof(double)) == 0 &&
         std::memcmp(a.centroid.data(), b.centroid.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.area_vector_a.data(), b.area_vector_a.data(), 3 * sizeof(double)) == 0;
}

// A rhombus (square turned 45 degrees) of half-diagonal r in plan.
std::vector<Vec2> diamond(double r) { return {{r, 0}, {0, r}, {-r, 0}, {0, -r}}; }

}  // namespace

TEST_CASE("offset boxes: volume, centroid and area vector in closed form", "[geometry][intersect]") {
  const auto a = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const auto b = ConvexPolyhedron::box(Vec3(0.5, 0.2, -0.3), Vec3(1.5, 1.2, 0.7));
  const auto o = intersect(a, b);
  CHECK(o.volume == Approx(0.5 * 0.8 * 0.7).epsilon(1e-14));
  CHECK((o.centroid - Vec3(0.75, 0.6, 0.35)).norm() < 1e-14);
  // Faces of the overlap on A: x = 1 (0.8 x 0.7, +x), y = 1 (0.5 x 0.7, +y), z = 0 (0.5 x 0.8, -z).
  CHECK((o.area_vector_a - Vec3(0.56, 0.35, -0.4)).norm() < 1e-14);
  CHECK(o.area == Approx(Vec3(0.56, 0.35, -0.4).norm()).epsilon(1e-14));
  const auto r = intersect(b, a);
  CHECK(r.volume == Approx(o.volume).epsilon(1e-14));
  CHECK((r.area_vector_a + o.area_vector_a).norm() < 1e-14);
}

TEST_CASE("prisms with coplanar faces: each overlap face counted once", "[geometry][intersect]") {
  const double h = 0.045;
  SECTION("diamonds side by side, same top and bottom planes") {
    // |x|+|y| <= 1 and |x-d|+|y| <= 1 overlap in a diamond of half-diagonal 1 - d/2.
    const auto a = ConvexPolyhedron::prism(diamond(1.0), 0.0, h);
    for (double d : {0.0, 0.3, 1.0, 1.7}) {
      const auto b = a.transformed(Mat3::Identity(), Vec3(d, 0, 0));
      const auto o = intersect(a, b);
      const double r = 1.0 - d / 2;
      CHECK(o.volume == Approx(2 * r * r * h).epsilon(1e-13));
      CHECK((o.centroid - Vec3(d / 2, 0, h / 2)).norm() < 1e-13);
      // Only the two slanted walls of A facing +x are inside B: their area
      // vectors sum to +x times the overlap's height times its width (2r).
      // At d = 0 the bodies coincide and all of A's closed surface counts: S_A = 0.
      const Vec3 expected = d == 0.0 ? Vec3::Zero() : Vec3(2 * r * h, 0, 0);
      CHECK((o.area_vector_a - expected).norm() < 1e-13);
      CHECK(intersect(b, a).volume == Approx(o.volume).epsilon(1e-13));
    }
  }
  SECTION("hexagonal prisms offset vertically, side walls coplanar") {
    const auto a = ConvexPolyhedron::prism(test::regular_polygon(6, 0.3), 0.0, h);
    const double area = 1.5 * std::sqrt(3.0) * 0.09;
    const auto b = a.transformed(Mat3::Identity(), Vec3(0, 0, 0.3 * h));
    const auto o = intersect(a, b);
    CHECK(o.volume == Approx(area * 0.7 * h).epsilon(1e-13));
    CHECK((o.centroid - Vec3(0, 0, 0.3 * h + 0.35 * h)).norm() < 1e-13);
    CHECK((o.area_vector_a - Vec3(0, 0, area)).norm() < 1e-13);  // A's top face
  }
  SECTION("identical bodies: the whole body, zero area vector") {
    const auto a = ConvexPolyhedron::prism(test::regular_polygon(6, 0.3, 0.1), 0.0, h)
                       .transformed(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(7, 1, 0));
    const auto o = intersect(a, a);
    REQUIRE(finite(o));
    CHECK(o.volume == Approx(mass_properties(a).volume).epsilon(1e-12));
    CHECK((o.centroid - mass_properties(a).centroid).norm() < 1e-12);
    CHECK(o.area < 1e-12);
  }
}

TEST_CASE("nested bodies", "[geometry][intersect]") {
  const auto big = ConvexPolyhedron::box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const auto small = ConvexPolyhedron::prism(test::regular_polygon(6, 0.2), -0.1, 0.2);
  const auto m = mass_properties(small);
  for (const auto& o : {intersect(big, small), intersect(small, big)}) {
    REQUIRE(finite(o));
    CHECK(o.volume == Approx(m.volume).epsilon(1e-13));
    CHECK((o.centroid - m.centroid).norm() < 1e-13);
    CHECK(o.area < 1e-13);  // no net area: either no faces on A, or all of A's closed surface
  }
}

TEST_CASE("degenerate contacts give zero or tiny volume and no NaN", "[geometry][intersect]") {
  const auto a = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  SECTION("face to face touching") {
    for (const Vec3& t : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0.3, 0.4, 1.0)}) {
      const auto b = a.transformed(Mat3::Identity(), t);
      const auto o = intersect(a, b);
      REQUIRE(finite(o));
      CHECK(o.volume == 0.0);
      CHECK(o.area == 0.0);
    }
  }
  SECTION("face to face touching after a rotation (planes equal only to rounding)") {
    const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
    const auto ra = a.transformed(R, Vec3(3, 2, 1));
    const auto rb = a.transformed(R, Vec3(3, 2, 1) + R * Vec3(0.2, 0.6, 1.0));
    const auto o = intersect(ra, rb);
    REQUIRE(finite(o));
    CHECK(o.volume == 0.0);
  }
  SECTION("edge to edge and vertex to face touching") {
    // Cube turned 45 degrees about y (top edge along y at height sqrt 2),
    // the other turned about x (bottom edge along x) resting on it.
    const Mat3 Ry = Eigen::AngleAxisd(pi / 4, Vec3::UnitY()).toRotationMatrix();
    const Mat3 Rx = Eigen::AngleAxisd(pi / 4, Vec3::UnitX()).toRotationMatrix();
    const auto c = ConvexPolyhedron::box(Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5));
    const double s = std::sqrt(0.5);
    const auto lower = c.transformed(Ry, Vec3(0, 0, 0));
    const auto upper = c.transformed(Rx, Vec3(0, 0, 2 * s));
    const auto o = intersect(lower, upper);
    REQUIRE(finite(o));
    CHECK(o.volume >= 0.0);
    CHECK(o.volume < 1e-14);
    const auto corner = ConvexPolyhedron::from_points(std::vector<Vec3>{
        Vec3(0.5, 0.5, 1.0), Vec3(1.5, 0.5, 2.0), Vec3(-0.5, 0.5, 2.0), Vec3(0.5, 1.5, 2.0), Vec3(0.5, -0.5, 2.0)});
    const auto ov = intersect(a, corner);  // pyramid apex on A's top face
    REQUIRE(finite(ov));
    CHECK(ov.volume == 0.0);
  }
  SECTION("barely overlapping") {
    for (double depth : {1e-6, 1e-9, 1e-11}) {
      const auto b = a.transformed(Mat3::Identity(), Vec3(0.25, 0.5, 1.0 - depth));
      const auto o = intersect(a, b);
      REQUIRE(finite(o));
      const double dz = 1.0 - (1.0 - depth);  // the depth as represented
      // Relative accuracy is limited to ~1e-16 / depth by the vertex coordinates.
      CHECK(o.volume == Approx(0.75 * 0.5 * dz).epsilon(1e-4));
      // A's top face inside B, and slivers of A's x = 1 and y = 1 walls.
      CHECK((o.area_vector_a - Vec3(0.5 * dz, 0.75 * dz, 0.375)).norm() < 1e-14);
    }
  }
}

TEST_CASE("area vector is minus the gradient of the volume in B's translation", "[geometry][intersect]") {
  std::mt19937_64 rng(3);
  int checked = 0;
  for (int k = 0; k < 200 && checked < 40; ++k) {
    const auto a = test::random_prism(rng, Vec3::Zero(), 0.05);
    const auto b = test::random_prism(rng, Vec3(0.5, 0.0, 0.0), 0.2);
    const auto o = intersect(a, b);
    if (o.volume < 1e-4) continue;
    const double step = 1e-5;
    Vec3 grad;
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = step * Vec3::Unit(i);
      grad[i] = (intersect(a, b.transformed(Mat3::Identity(), e)).volume -
                 intersect(a, b.transformed(Mat3::Identity(), -e)).volume) / (2 * step);
    }
    INFO("pair " << k << " S_A " << o.area_vector_a.transpose() << " -grad " << -grad.transpose());
    CHECK((o.area_vector_a + grad).norm() < 1e-5 * o.area);
    // Symmetry: S_A(A,B) = -S_A(B,A) and the volumes agree.
    const auto r = intersect(b, a);
    CHECK((r.area_vector_a + o.area_vector_a).norm() < 1e-12 * o.area);
    CHECK(r.volume == Approx(o.volume).epsilon(1e-12));
    CHECK((r.centroid - o.centroid).norm() < 1e-12);
    ++checked;
  }
  CHECK(checked == 40);
}

namespace {

// The overlap of a and b (with the cut, if any) when B is turned by R about
// c and then moved by t, its cut (if B's) moving with it.
Overlap overlap_with_b_moved(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane* cut, bool cut_a,
                             const Mat3& R, const Vec3& c, const Vec3& t) {
  const ConvexPolyhedron moved = b.transformed(R, c - R * c + t);
  if (!cut) return intersect(a, moved);
  Plane p = *cut;
  if (!cut_a) {
    p.normal = R * cut->normal;
    p.offset = cut->offset - cut->normal.dot(c) + p.normal.dot(c) + p.normal.dot(t);
  }
  return intersect_cut(a, moved, p, cut_a);
}

// The volume of a x b (with the cut, if any) when B turns by angle about
// the unit axis through c, its cut (if B's) turning with it.
double volume_with_b_turned(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane* cut, bool cut_a,
                            const Vec3& c, const Vec3& axis, double angle) {
  return overlap_with_b_moved(a, b, cut, cut_a, Eigen::AngleAxisd(angle, axis).toRotationMatrix(), c, Vec3::Zero())
      .volume;
}

}  // namespace

TEST_CASE("area moment is minus the gradient of the volume in B's turn about the centroid", "[geometry][intersect]") {
  // dV = -M_A . theta_b for B turning about the overlap's centroid; with a
  // cut on either body (B's turns with it), and M_A(A, B) = -M_A(B, A).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 400 && checked < 60; ++k) {
    const auto a = test::random_prism(rng, Vec3::Zero(), 0.05);
    const auto b = test::random_prism(rng, Vec3(0.5, 0.0, 0.0), 0.2);
    const Overlap full = intersect(a, b);
    if (full.volume < 1e-4) continue;
    Plane cut;
    cut.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    cut.offset = cut.normal.dot(full.centroid) + 0.05 * u(rng);
    const int kind = checked % 3;  // no cut, A cut, B cut
    const bool cut_a = kind == 1;
    const Overlap o = kind == 0 ? full : intersect_cut(a, b, cut, cut_a);
    if (o.volume < 1e-5) continue;
    const double step = 1e-5;
    Vec3 grad;
    for (int i = 0; i < 3; ++i)
      grad[i] = (volume_with_b_turned(a, b, kind ? &cut : nullptr, cut_a, o.centroid, Vec3::Unit(i), step) -
                 volume_with_b_turned(a, b, kind ? &cut : nullptr, cut_a, o.centroid, Vec3::Unit(i), -step)) /
                (2 * step);
    // (the turn moves B's surface by up to its size, about 1 m, per radian)
    INFO("pair " << k << " kind " << kind << " M_A " << o.area_moment_a.transpose() << " -grad " << -grad.transpose());
    CHECK((o.area_moment_a + grad).norm() < 1e-5 * o.area);
    if (kind == 0) CHECK((intersect(b, a).area_moment_a + o.area_moment_a).norm() < 1e-12 * o.area);
    ++checked;
  }
  CHECK(checked == 60);
}

TEST_CASE("overlap moments of a flat layer under a box in closed form", "[geometry][intersect]") {
  // A box B of half-widths a, b pressed t into a floor A (z <= 0): the
  // overlap is the layer [-a, a] x [-b, b] x [-t, 0], whose only face on A's
  // surface is the top. G_A = (V / 2) e_z e_z^T: B moved sideways carries
  // the layer, moved up by d halves it from below (the centroid rises d/2).
  // H_A: B turned by theta about x moves the centroid by -theta b^2 / (3 t)
  // along y (the layer's rocking stiffness), about y by +theta a^2 / (3 t)
  // along x.
  const double a = 0.3, b = 0.2, t = 1e-3;
  const auto floor = ConvexPolyhedron::box(Vec3(-1, -1, -1), Vec3(1, 1, 0));
  const auto block = ConvexPolyhedron::box(Vec3(-a, -b, -t), Vec3(a, b, 1));
  OverlapMoments m;
  const Overlap o = intersect(floor, block, m);
  const double area = 4 * a * b, volume = area * t;
  REQUIRE(o.volume == Approx(volume).epsilon(1e-12));
  Mat3 g = Mat3::Zero(), h = Mat3::Zero();
  g(2, 2) = volume / 2;
  h(0, 1) = -area * a * a / 3;
  h(1, 0) = area * b * b / 3;
  INFO("G_A\n" << m.translation << "\nH_A\n" << m.rotation);
  CHECK((m.translation - g).norm() < 1e-12 * volume);
  CHECK((m.rotation - h).norm() < 1e-12 * area * a * a);
  // Swapped, the sums are over the block's faces: V I - G and -H.
  OverlapMoments swapped;
  intersect(block, floor, swapped);
  CHECK((swapped.translation - (volume * Mat3::Identity() - g)).norm() < 1e-12 * volume);
  CHECK((swapped.rotation + h).norm() < 1e-12 * area * a * a);
}

TEST_CASE("overlap moments give the centroid's gradient in B's motion", "[geometry][intersect]") {
  // dx_c = [(V I - G_A) d - H_A theta] / V for B moved by d and turned by
  // theta about the centroid, against central differences; with a cut on
  // either body (B's moves with it), and the cut pass (which sums B's faces
  // when A is cut) against the clipped body's intersection.
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 400 && checked < 60; ++k) {
    const auto a = test::random_prism(rng, Vec3::Zero(), 0.05);
    const auto b = test::random_prism(rng, Vec3(0.5, 0.0, 0.0), 0.2);
    OverlapMoments m;
    const Overlap full = intersect(a, b, m);
    if (full.volume < 1e-4) continue;
    Plane cut;
    cut.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    cut.offset = cut.normal.dot(full.centroid) + 0.05 * u(rng);
    const int kind = checked % 3;  // no cut, A cut, B cut
    const bool cut_a = kind == 1;
    const Plane* c = kind ? &cut : nullptr;
    Overlap o = full;
    if (kind) {
      UncutOverlap uncut;
      o = intersect_cut(a, b, cut, cut_a, bounding_sphere(a), bounding_sphere(b), uncut, &m);
      if (o.volume < 1e-5) continue;
      OverlapMoments clipped;
      const Overlap same = cut_a ? intersect(clip(a, cut), b, clipped) : intersect(a, clip(b, cut), clipped);
      REQUIRE(same.volume == Approx(o.volume).epsilon(1e-10));
      CHECK((clipped.translation - m.translation).norm() < 1e-10 * o.volume);
      CHECK((clipped.rotation - m.rotation).norm() < 1e-10 * o.volume);
    }
    const double step = 1e-5;
    Mat3 by_translation, by_turn;
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = step * Vec3::Unit(i);
      const Mat3 I = Mat3::Identity();
      const Mat3 turn_plus = Eigen::AngleAxisd(step, Vec3::Unit(i)).toRotationMatrix();
      const Mat3 turn_minus = Eigen::AngleAxisd(-step, Vec3::Unit(i)).toRotationMatrix();
      by_translation.col(i) = (overlap_with_b_moved(a, b, c, cut_a, I, o.centroid, e).centroid -
                               overlap_with_b_moved(a, b, c, cut_a, I, o.centroid, -e).centroid) / (2 * step);
      by_turn.col(i) = (overlap_with_b_moved(a, b, c, cut_a, turn_plus, o.centroid, Vec3::Zero()).centroid -
                        overlap_with_b_moved(a, b, c, cut_a, turn_minus, o.centroid, Vec3::Zero()).centroid) /
                       (2 * step);
    }
    const Mat3 translation = (o.volume * Mat3::Identity() - m.translation) / o.volume;
    const Mat3 turn = -m.rotation / o.volume;
    INFO("pair " << k << " kind " << kind << "\n(V I - G)/V\n" << translation << "\ndifferences\n" << by_translation
                 << "\n-H/V\n" << turn << "\ndifferences\n" << by_turn);
    // (dimensionless, and metres per radian with bodies of about 1 m)
    CHECK((translation - by_translation).norm() < 1e-6 * (1.0 + translation.norm()));
    CHECK((turn - by_turn).norm() < 1e-6 * (1.0 + turn.norm()));
    ++checked;
  }
  CHECK(checked == 60);
}

TEST_CASE("intersection is deterministic to the bit", "[geometry][intersect]") {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 100; ++k) {
    const auto a = test::random_prism(rng, Vec3::Zero(), 0.05);
    const auto b = test::random_prism(rng, Vec3(0.4, 0.1, 0.0), 0.3);
    const auto first = intersect(a, b);
    const auto second = intersect(a, b);
    CHECK(same_bits(first, second));
    CHECK(finite(first));
    CHECK(first.volume >= 0.0);
  }
}

TEST_CASE("bad input is rejected with a clear message", "[geometry][validate]") {
  using Catch::Matchers::Contains;
  const std::vector<Vec2> cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  CHECK_THROWS_WITH(ConvexPolyhedron::prism(cw, 0, 1), Contains("clockwise"));
  const std::vector<Vec2> dart = {{0, 0}, {2, 0}, {1, 0.3}, {1, 2}};
  CHECK_THROWS_WITH(ConvexPolyhedron::prism(dart, 0, 1), Contains("not convex"));
  const std::vector<Vec2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK_THROWS_WITH(ConvexPolyhedron::prism(sq, 1, 1), Contains("z_top"));
  CHECK_THROWS_WITH(ConvexPolyhedron::from_points(std::vector<Vec3>{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                                                    Vec3(1, 1, 0)}),
                    Contains("coplanar"));
  auto box = ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  auto flipped = box;
  std::reverse(flipped.faces[2].begin(), flipped.faces[2].end());
  CHECK_THROWS_WITH(flipped.validate(), Contains("orientation"));
  auto dented = box;
  dented.vertices[0] = Vec3(0.5, 0.5, 0.5);
  CHECK_THROWS_WITH(dented.validate(), Contains("face"));
  CHECK_THROWS_WITH(ConvexPolyhedron{}.validate(), Contains("empty"));
}

TEST_CASE("fast and general intersection paths give identical bits", "[geometry][intersect]") {
  std::mt19937_64 rng(17);
  int overlaps = 0;
  for (int k = 0; k < 200; ++k) {
    const auto a = test::random_prism(rng, Vec3::Zero(), 0.05);
    const auto b = test::random_prism(rng, Vec3(0.4, 0.1, 0.0), 0.3);
    const auto fast = intersect(a, b);
    const auto general = detail::intersect_general_path(a, b);
    CHECK(same_bits(fast, general));
    overlaps += fast.volume > 0.0;
  }
  CHECK(overlaps > 100);
  // Coplanar and identical cases take the same decisions on both paths.
  const auto hex = ConvexPolyhedron::prism(test::regular_polygon(6, 0.3), 0.0, 0.045);
  for (const Vec3& t : {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0, 0.01), Vec3(0.0, 0.6 * std::sqrt(0.75), 0)}) {
    const auto b = hex.transformed(Mat3::Identity(), t);
    CHECK(same_bits(intersect(hex, b), detail::intersect_general_path(hex, b)));
  }
}

TEST_CASE("many-sided prisms take the general path and match closed forms", "[geometry][intersect]") {
  // 100-gon prisms (102 faces): a and its vertical translate c (coplanar
  // side walls), and b, a turned about z by 0.3 rad and raised.
  const auto plan = test::regular_polygon(100, 0.5);
  const auto a = ConvexPolyhedron::prism(plan, 0.0, 1.0);
  const auto b = a.transformed(Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix(), Vec3(0, 0, 0.25));
  const double area = 0.5 * 100 * 0.25 * std::sin(2 * pi / 100);
  const auto c = a.transformed(Mat3::Identity(), Vec3(0, 0, 0.25));
  const auto o = intersect(a, c);
  CHECK(o.volume == Approx(area * 0.75).epsilon(1e-12));
  CHECK((o.centroid - Vec3(0, 0, 0.625)).norm() < 1e-12);
  CHECK((o.area_vector_a - Vec3(0, 0, area)).norm() < 1e-12);
  const auto ob = intersect(a, b);
  // The plan overlap of two 100-gons turned by 0.3 rad (not a multiple of
  // 2 pi / 100) is a 200-gon between the in- and circumscribed circles.
  CHECK(ob.volume > 0.75 * pi * std::pow(0.5 * std::cos(pi / 100), 2));
  CHECK(ob.volume < 0.75 * area);
  // A box wholly inside the turned 100-gon prism's overlap region.
  const auto box = ConvexPolyhedron::box(Vec3(-0.2, -0.2, 0.3), Vec3(0.2, 0.2, 0.9));
  CHECK(intersect(b, box).volume == Approx(0.16 * 0.6).epsilon(1e-12));
}

TEST_CASE("grid-aligned boxes under a common rotation: coplanar faces only up to rounding", "[geometry][intersect]") {
  // Boxes with corners on a 0.25 m grid share face planes, edges and
  // vertices with each other. Rotated together, the shared planes agree only
  // to rounding; the overlap must still be the closed-form product of the
  // interval overlaps, with no NaN and no double-counted face.
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> g(0, 4);
  auto random_box = [&]() {
    Vec3 lo, hi;
    for (int i = 0; i < 3; ++i) {
      int a = g(rng), b = g(rng);
      while (b == a) b = g(rng);
      lo[i] = 0.25 * std::min(a, b);
      hi[i] = 0.25 * std::max(a, b);
    }
    return std::pair{lo, hi};
  };
  int coplanar_pairs = 0;
  for (int k = 0; k < 300; ++k) {
    const auto [alo, ahi] = random_box();
    const auto [blo, bhi] = random_box();
    double expected = 1.0;
    Vec3 centre;
    for (int i = 0; i < 3; ++i) {
      const double lo = std::max(alo[i], blo[i]), hi = std::min(ahi[i], bhi[i]);
      expected *= std::max(0.0, hi - lo);
      centre[i] = 0.5 * (lo + hi);
      coplanar_pairs += alo[i] == blo[i] || ahi[i] == bhi[i] || alo[i] == bhi[i] || ahi[i] == blo[i];
    }
    // S_A in the boxes' frame: A's face at ahi[i] (alo[i]) lies on the
    // overlap when it is inside B's slab, a coplanar face counting on A.
    Vec3 s_a = Vec3::Zero();
    if (expected > 0.0)
      for (int i = 0; i < 3; ++i) {
        const double area = expected / (std::min(ahi[i], bhi[i]) - std::max(alo[i], blo[i]));
        if (blo[i] < ahi[i] && ahi[i] <= bhi[i]) s_a[i] += area;
        if (blo[i] <= alo[i] && alo[i] < bhi[i]) s_a[i] -= area;
      }
    const Mat3 R = k % 3 == 0 ? Mat3::Identity() : test::random_rotation(rng);
    const Vec3 t(3.0, -1.0, 0.5);
    const auto a = ConvexPolyhedron::box(alo, ahi).transformed(R, t);
    const auto b = ConvexPolyhedron::box(blo, bhi).transformed(R, t);
    const auto o = intersect(a, b);
    INFO("pair " << k << " expected " << expected << " got " << o.volume);
    REQUIRE(finite(o));
    CHECK(std::abs(o.volume - expected) <= 1e-12);
    CHECK((o.area_vector_a - R * s_a).norm() <= 1e-12);
    if (expected > 1e-9) CHECK((o.centroid - (R * centre + t)).norm() < 1e-11);
    const auto r = intersect(b, a);
    CHECK(std::abs(r.volume - expected) <= 1e-12);
  }
  CHECK(coplanar_pairs > 300);
}

TEST_CASE("an empty intersect_cut tells whether the uncut bodies overlap only where that is certain",
          "[geometry][intersect]") {
  // A crushed pair that overlaps only in crushed volume: the cut leaves
  // nothing of the overlap. The verdict must agree with intersect(a, b)
  // whenever it is given. It is given for 45 % of the overlapping pairs
  // here (the others cross only edge to edge, with no vertex inside) and
  // 86 % of the apart ones; in a settled rubble pile it saves nearly every
  // second pass (docs/performance.md).
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int known_overlapping = 0, known_apart = 0, overlapping_pairs = 0, apart_pairs = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const ConvexPolyhedron a = test::random_prism(rng, Vec3::Zero(), 0.0);
    const ConvexPolyhedron b = test::random_prism(rng, Vec3::Zero(), 0.6 + 0.6 * std::abs(u(rng)));
    Plane cut;
    cut.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    cut.offset = 0.5 * u(rng);
    for (const bool cut_a : {true, false}) {
      UncutOverlap verdict = UncutOverlap::unknown;
      const Overlap o = intersect_cut(a, b, cut, cut_a, bounding_sphere(a), bounding_sphere(b), verdict);
      if (!o.empty()) continue;
      const Overlap full = intersect(a, b);
      const bool overlapping = !full.empty() && full.area > 0.0;
      ++(overlapping ? overlapping_pairs : apart_pairs);
      INFO("trial " << trial << (cut_a ? ", A cut" : ", B cut") << ": full overlap " << full.volume);
      if (verdict == UncutOverlap::overlapping) {
        CHECK(overlapping);
        ++known_overlapping;
      } else if (verdict == UncutOverlap::apart) {
        CHECK_FALSE(overlapping);
        ++known_apart;
      }
    }
  }
  INFO("empty cut overlaps: " << overlapping_pairs << " overlapping (" << known_overlapping << " known), "
                                << apart_pairs << " apart (" << known_apart << " known)");
  CHECK(overlapping_pairs > 100);
  CHECK(known_overlapping > overlapping_pairs / 3);
  CHECK(known_apart > apart_pairs / 2);
}

TEST_CASE("intersect_cut equals intersecting the clipped body, either body cut", "[geometry][intersect]") {
  // The crushed pair's elastic overlap: A (or B) blunted by a cut plane
  // through the overlap, against building the clipped body and intersecting.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexPolyhedron a = test::random_prism(rng, Vec3::Zero(), 0.0);
    const ConvexPolyhedron b = test::random_prism(rng, Vec3::Zero(), 0.6);
    const Overlap full = intersect(a, b);
    if (full.empty()) continue;
    Plane cut;
    cut.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    cut.offset = cut.normal.dot(full.centroid) + 0.2 * u(rng);  // through or near the overlap
    for (const bool cut_a : {true, false}) {
      const Overlap fast = intersect_cut(a, b, cut, cut_a);
      const ConvexPolyhedron blunted = clip(cut_a ? a : b, cut);
      const Overlap ref = blunted.empty() ? Overlap{} : cut_a ? intersect(blunted, b) : intersect(a, blunted);
      INFO("trial " << trial << (cut_a ? ", A cut" : ", B cut"));
      REQUIRE(finite(fast));
      const double scale = std::cbrt(full.volume);  // a length of the overlap
      CHECK(std::abs(fast.volume - ref.volume) <= 1e-10 * full.volume);
      CHECK(std::abs(fast.area - ref.area) <= 1e-10 * scale * scale);
      CHECK((fast.area_vector_a - ref.area_vector_a).norm() <= 1e-10 * scale * scale);
      INFO("volumes " << fast.volume << " " << ref.volume << " of " << full.volume << "; centroid gap " << (fast.centroid - ref.centroid).norm() << " scale " << scale);
      // Centroids come from moments about points on the bodies: their
      // rounding is relative to the bodies' size (about 1 m here), not the
      // overlap's, which may be a millimetre sliver.
      if (ref.volume > 1e-6 * full.volume) CHECK((fast.centroid - ref.centroid).norm() <= 1e-9);
      ++compared;
    }
  }
  CHECK(compared > 300);
}
