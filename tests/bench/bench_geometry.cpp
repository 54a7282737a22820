// Geometry kernel micro-benchmarks: intersection of two hexagonal-plan ice
// prisms (overlapping, and a rejected near miss), buoyancy clipping of a
// floating prism, mass properties and convex hull.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ice/geometry.hpp"

using namespace ice;

namespace {

// A hexagonal ice element of the validation case's size: circumradius
// 0.1 m, thickness 0.045 m.
ConvexPolyhedron hex_element(const Mat3& R, const Vec3& t) {
  std::vector<Vec2> plan;
  for (int i = 0; i < 6; ++i) plan.emplace_back(0.1 * std::cos(pi / 3 * i), 0.1 * std::sin(pi / 3 * i));
  return ConvexPolyhedron::prism(plan, -0.0225, 0.0225).transformed(R, t);
}

Mat3 tilt(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// Two elements in general position (tilted, rotated in plan) whose side
// walls and top faces overlap by a few millimetres.
void BM_IntersectOverlappingHexPrisms(benchmark::State& state) {
  const auto a = hex_element(tilt(0.05, Vec3(1, 2, 0)), Vec3(3.0, 1.0, 0.0));
  const auto b = hex_element(tilt(0.3, Vec3(0.2, 0.1, 1)), Vec3(3.0 + 0.185, 1.02, 0.004));
  const Overlap o = intersect(a, b);
  if (!(o.volume > 0.0)) state.SkipWithError("pair does not overlap");
  for (auto _ : state) {
    Overlap r = intersect(a, b);
    benchmark::DoNotOptimize(r);
  }
  state.counters["volume_m3"] = o.volume;
}
BENCHMARK(BM_IntersectOverlappingHexPrisms);

// The overlapping pair with A blunted by a cut (a crushed contact): the
// one-pass intersect_cut against building clip(A) and intersecting it
// (which it must equal to rounding).
Plane blunting_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  const Overlap full = intersect(a, b);
  const Vec3 n = full.area_vector_a / full.area;  // from A into B
  double tip = -INFINITY;
  for (const Vec3& v : a.vertices) tip = std::max(tip, n.dot(v));
  return Plane{n, tip - 0.002};  // 2 mm off A's deepest point
}

void BM_IntersectCutOverlappingHexPrisms(benchmark::State& state) {
  const auto a = hex_element(tilt(0.05, Vec3(1, 2, 0)), Vec3(3.0, 1.0, 0.0));
  const auto b = hex_element(tilt(0.3, Vec3(0.2, 0.1, 1)), Vec3(3.0 + 0.185, 1.02, 0.004));
  const Plane cut = blunting_cut(a, b);
  const Overlap o = intersect_cut(a, b, cut, true), ref = intersect(clip(a, cut), b);
  if (!(o.volume > 0.0)) state.SkipWithError("cut pair does not overlap");
  if (std::abs(o.volume - ref.volume) > 1e-12 * ref.volume || (o.centroid - ref.centroid).norm() > 1e-12 ||
      (o.area_vector_a - ref.area_vector_a).norm() > 1e-12 * ref.area)
    state.SkipWithError("intersect_cut disagrees with intersect(clip(a, cut), b)");
  // The same with B blunted instead.
  const Vec3 n = intersect(a, b).area_vector_a.normalized();
  double tip = INFINITY;
  for (const Vec3& v : b.vertices) tip = std::min(tip, n.dot(v));
  const Plane cut_b{-n, -(tip + 0.002)};
  const Overlap ob = intersect_cut(a, b, cut_b, false), rb = intersect(a, clip(b, cut_b));
  if (!(ob.volume > 0.0) || std::abs(ob.volume - rb.volume) > 1e-12 * rb.volume ||
      (ob.centroid - rb.centroid).norm() > 1e-12 || (ob.area_vector_a - rb.area_vector_a).norm() > 1e-12 * rb.area)
    state.SkipWithError("intersect_cut disagrees with intersect(a, clip(b, cut))");
  for (auto _ : state) {
    Overlap r = intersect_cut(a, b, cut, true);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_IntersectCutOverlappingHexPrisms);

void BM_ClipThenIntersectOverlappingHexPrisms(benchmark::State& state) {
  const auto a = hex_element(tilt(0.05, Vec3(1, 2, 0)), Vec3(3.0, 1.0, 0.0));
  const auto b = hex_element(tilt(0.3, Vec3(0.2, 0.1, 1)), Vec3(3.0 + 0.185, 1.02, 0.004));
  const Plane cut = blunting_cut(a, b);
  for (auto _ : state) {
    Overlap r = intersect(clip(a, cut), b);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ClipThenIntersectOverlappingHexPrisms);

// Same pair moved 1 mm apart: bounding spheres overlap, a face plane separates.
void BM_IntersectNearMissHexPrisms(benchmark::State& state) {
  const auto a = hex_element(tilt(0.05, Vec3(1, 2, 0)), Vec3(3.0, 1.0, 0.0));
  // Flat side walls face +-y in the element frame: gap of 1 mm across them.
  const Mat3 R = tilt(0.05, Vec3(1, 2, 0));
  const auto b = hex_element(R, Vec3(3.0, 1.0, 0.0) + R * Vec3(0.0, 2 * 0.1 * std::sqrt(0.75) + 0.001, 0.0));
  if (intersect(a, b).volume != 0.0) state.SkipWithError("pair overlaps");
  for (auto _ : state) {
    Overlap r = intersect(a, b);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_IntersectNearMissHexPrisms);

// Pair far apart: rejected by the bounding spheres alone.
void BM_IntersectFarHexPrisms(benchmark::State& state) {
  const auto a = hex_element(Mat3::Identity(), Vec3(3.0, 1.0, 0.0));
  const auto b = hex_element(Mat3::Identity(), Vec3(3.5, 1.0, 0.0));
  for (auto _ : state) {
    Overlap r = intersect(a, b);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_IntersectFarHexPrisms);

// A floating element heeled by 0.1 rad, cut by the water surface.
void BM_ClippedVolumeFloatingHexPrism(benchmark::State& state) {
  const auto p = hex_element(tilt(0.1, Vec3(1, 0.3, 0)), Vec3(3.0, 1.0, 0.02));
  const Plane water{Vec3::UnitZ(), 0.0};
  for (auto _ : state) {
    ClippedVolume r = clipped_volume(p, water);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ClippedVolumeFloatingHexPrism);

void BM_ClipFloatingHexPrism(benchmark::State& state) {
  const auto p = hex_element(tilt(0.1, Vec3(1, 0.3, 0)), Vec3(3.0, 1.0, 0.02));
  const Plane water{Vec3::UnitZ(), 0.0};
  for (auto _ : state) {
    ConvexPolyhedron r = clip(p, water);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ClipFloatingHexPrism);

void BM_MassPropertiesHexPrism(benchmark::State& state) {
  const auto p = hex_element(tilt(0.1, Vec3(1, 0.3, 0)), Vec3(3.0, 1.0, 0.02));
  for (auto _ : state) {
    MassProperties m = mass_properties(p);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MassPropertiesHexPrism);

void BM_ConvexHullHexPrismPoints(benchmark::State& state) {
  const auto p = hex_element(tilt(0.1, Vec3(1, 0.3, 0)), Vec3(3.0, 1.0, 0.02));
  for (auto _ : state) {
    ConvexPolyhedron h = ConvexPolyhedron::from_points(p.vertices);
    benchmark::DoNotOptimize(h);
  }
}
BENCHMARK(BM_ConvexHullHexPrismPoints);

}  // namespace

BENCHMARK_MAIN();
