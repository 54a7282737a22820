// Colour fields: fragments over intact beams, per-body damage, ranges, maps.
#include <catch2/catch.hpp>
#include <cmath>

#include "icerender/colour.hpp"
#include "tiny_scene.hpp"

using namespace ice;
using namespace ice::render;

namespace {
// A chain of n unit cubes along x joined by beams 0-1, 1-2, ...
SceneModel chain(int n) {
  SceneModel s;
  for (int i = 0; i < n; ++i) {
    Vec3 c;
    s.shapes.push_back(centred_prism({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0, 1, &c));
    s.roles.push_back(BodyRole::ice);
    if (i + 1 < n) s.beams.push_back({i, i + 1});
  }
  return s;
}
}  // namespace

TEST_CASE("fragments: connected components over beams that are not fully broken", "[render]") {
  SceneModel s = chain(6);
  s.roles[5] = BodyRole::structure;  // not ice: no fragment
  std::vector<float> d = {0.0f, 0.99f, 1.0f, 0.2f, 0.0f};
  auto id = fragment_ids(s, d);
  CHECK(id == std::vector<int>{0, 0, 0, 3, 3, -1});
  CHECK(main_fragment(id) == 0);
  // Breaking 0-1 leaves {1, 2} and {3, 4} of equal size: ties go to the smallest id.
  d[0] = 1.0f;
  id = fragment_ids(s, d);
  CHECK(id == std::vector<int>{0, 1, 1, 3, 3, -1});
  CHECK(main_fragment(id) == 1);
}

TEST_CASE("per-body damage is the max or mean over its beams", "[render]") {
  SceneModel s = chain(4);
  std::vector<float> d = {0.2f, 0.6f, 1.0f};
  auto mx = body_damage(s, d, DamageReduce::max);
  auto mean = body_damage(s, d, DamageReduce::mean);
  CHECK(mx[0] == Approx(0.2));
  CHECK(mx[1] == Approx(0.6));
  CHECK(mx[3] == Approx(1.0));
  CHECK(mean[1] == Approx(0.4));
  CHECK(mean[2] == Approx(0.8));
}

TEST_CASE("field values and ranges: speed from 0, elevation from the water surface", "[render]") {
  auto t = test::tiny_scene();
  t.scene.water_z = 0.5;
  auto el = body_values(t.scene, t.frame, ColourField::elevation);
  CHECK(el[0] == Approx(t.frame.position[0].z() - 0.5));
  CHECK(std::isnan(el[13]));  // ice cover: fixed colour, no value
  Range r = field_range(t.scene, {t.frame}, ColourField::speed);
  CHECK(r.lo == 0.0);
  CHECK(r.hi == Approx(0.05 + 0.01 * 11));  // fastest ice body: index 11
  CHECK(field_range(t.scene, {t.frame}, ColourField::damage) == Range{0.0, 1.0});
  // A constant field gets a drawable (non-empty) range.
  RunFrame f = t.frame;
  for (auto& v : f.velocity) v = Vec3::Zero();
  Range z = field_range(t.scene, {f}, ColourField::speed);
  CHECK(z.hi > z.lo);
}

TEST_CASE("colour maps: ends, monotone lightness of the damage map, fixed role colours", "[render]") {
  CHECK(viridis(0.0) == viridis(-1.0));
  CHECK(viridis(1.0) == viridis(2.0));
  CHECK(viridis(1.0).g > 0.85f);
  auto lum = [](Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  for (int k = 0; k < 10; ++k) CHECK(lum(damage_map(k / 10.0)) >= lum(damage_map((k + 1) / 10.0)) - 1e-6);
  auto t = test::tiny_scene();
  auto c = body_colours(t.scene, t.frame, ColourField::fragment, {0, 1});
  CHECK(c[12] == structure_colour);
  CHECK(c[13] == ice_cover_colour);
  // All strip beams are intact only when damage < 1: the tiny scene breaks every fourth+3 beam.
  auto ids = fragment_ids(t.scene, t.frame.beam_damage);
  CHECK(c[0] == (ids[0] == main_fragment(ids) ? ice_sheet_colour : fragment_colour(ids[0])));
  CHECK(!(fragment_colour(1) == fragment_colour(2)));
}
