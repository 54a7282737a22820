// A fixed tiny scene for the renderer tests: a floating strip of prisms
// (hexagons and squares) joined by beams, two broken fragments (one riding
// up the slope, one tilted in the water), a 50-degree inclined plane and a
// block of static ice cover.
#pragma once
#include <cmath>

#include "icerender/scene.hpp"

namespace ice::render::test {

inline ConvexPolyhedron rotated(const ConvexPolyhedron& p, const Mat3& R) {
  ConvexPolyhedron q = p;
  for (auto& v : q.vertices) v = R * v;
  for (auto& pl : q.planes) pl.normal = R * pl.normal;
  return q;
}

struct TinyScene {
  SceneModel scene;
  RunFrame frame;
};

inline TinyScene tiny_scene() {
  TinyScene t;
  SceneModel& s = t.scene;
  std::vector<Vec3> pos;
  auto add = [&](const ConvexPolyhedron& shape, const Vec3& at, BodyRole role) {
    s.shapes.push_back(shape);
    s.roles.push_back(role);
    pos.push_back(at);
    return static_cast<int>(s.shapes.size()) - 1;
  };
  const double h = 0.1, z0 = -0.09, z1 = 0.01;
  // The strip: 2 rows x 5 squares of 0.34 m, x from 0.3 m, y in [-0.34, 0.34].
  int grid[2][5];
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 5; ++c) {
      double x = 0.3 + 0.34 * c, y = -0.34 + 0.34 * r;
      std::vector<Vec2> plan = {{x, y}, {x + 0.34, y}, {x + 0.34, y + 0.34}, {x, y + 0.34}};
      if ((r + c) % 2 == 0) {  // some hexagon-like cells: cut corners
        plan = {{x + 0.06, y}, {x + 0.28, y}, {x + 0.34, y + 0.17}, {x + 0.28, y + 0.34}, {x + 0.06, y + 0.34}, {x, y + 0.17}};
      }
      Vec3 c0;
      auto shape = centred_prism(plan, z0, z1, &c0);
      grid[r][c] = add(shape, c0, BodyRole::ice);
    }
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 5; ++c) {
      if (c + 1 < 5) s.beams.push_back({grid[r][c], grid[r][c + 1]});
      if (r + 1 < 2) s.beams.push_back({grid[r][c], grid[r + 1][c]});
    }
  // Fragment riding up the slope (tilted 50 degrees about y) and one tilted in the water.
  {
    Vec3 c0;
    auto shape = centred_prism({{0, 0}, {0.3, 0}, {0.3, 0.3}, {0, 0.3}}, 0, h, &c0);
    add(rotated(shape, Eigen::AngleAxisd(50.5 * pi / 180, Vec3::UnitY()).toRotationMatrix()), Vec3(-0.26, -0.15, 0.125),
        BodyRole::ice);
    auto tri = centred_prism({{0, 0}, {0.3, 0.05}, {0.1, 0.28}}, 0, h, &c0);
    add(rotated(tri, Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized()).toRotationMatrix()), Vec3(0.15, 0.22, -0.02),
        BodyRole::ice);
  }
  // The structure: a wedge whose 50-degree face looks at the sheet (+x),
  // extruded across y; plan (u, v) = (x, z), extruded along w = -y.
  {
    Vec3 c0;
    auto wedge = centred_prism({{0.1, -0.4}, {-0.6, 0.45}, {-0.6, -0.4}}, -0.7, 0.7, &c0);
    Mat3 R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // (u, v, w) -> (u, -w, v)
    add(rotated(wedge, R), R * c0, BodyRole::structure);
  }
  // Static ice cover beside the strip, across a gap.
  {
    Vec3 c0;
    auto cover = centred_prism({{0.3, 0.42}, {2.0, 0.42}, {2.0, 0.9}, {0.3, 0.9}}, z0, z1, &c0);
    add(cover, c0, BodyRole::ice_cover);
  }
  t.frame = rest_frame(s, pos);
  // The fragments' poses are in their shapes already; give them speed and damage.
  for (size_t i = 0; i < pos.size(); ++i) t.frame.velocity[i] = Vec3(-0.05 - 0.01 * i, 0, 0);
  for (size_t k = 0; k < s.beams.size(); ++k) t.frame.beam_damage[k] = static_cast<float>((k % 4) / 3.0);
  t.frame.time = 12.5;
  t.frame.pushed_length = 0.625;
  return t;
}

}  // namespace ice::render::test
