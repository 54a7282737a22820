// Shapes and random poses shared by the geometry tests.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ice/geometry.hpp"

namespace ice::test {

inline std::vector<Vec2> regular_polygon(int n, double circumradius, double phase = 0.0) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * pi * i / n;
    p.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
  }
  return p;
}

inline Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Quat q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// Convex plan polygon: n points at sorted random angles on an ellipse.
inline std::vector<Vec2> random_convex_plan(std::mt19937_64& rng, int n, double size) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> ang(n);
  for (;;) {
    for (double& a : ang) a = 2.0 * pi * u(rng);
    std::sort(ang.begin(), ang.end());
    double min_gap = 2.0 * pi - (ang.back() - ang.front());
    for (int i = 0; i + 1 < n; ++i) min_gap = std::min(min_gap, ang[i + 1] - ang[i]);
    if (min_gap > 0.15) break;
  }
  const double ax = size * (0.6 + 0.4 * u(rng)), ay = size * (0.6 + 0.4 * u(rng));
  std::vector<Vec2> p;
  for (double a : ang) p.emplace_back(ax * std::cos(a), ay * std::sin(a));
  return p;
}

// A random prism of about unit size, centred near the origin, random pose
// with its centre within `spread` of `centre`.
inline ConvexPolyhedron random_prism(std::mt19937_64& rng, const Vec3& centre, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> nv(3, 8);
  const auto plan = random_convex_plan(rng, nv(rng), 0.5);
  const double h = 0.3 + 0.3 * (u(rng) + 1.0);
  const auto p = ConvexPolyhedron::prism(plan, -0.5 * h, 0.5 * h);
  const Vec3 t = centre + spread * Vec3(u(rng), u(rng), u(rng));
  return p.transformed(random_rotation(rng), t);
}

}  // namespace ice::test
