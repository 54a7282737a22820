#include "icerender/colour.hpp"

#include <algorithm>
#include <cmath>

namespace ice::render {

namespace {
Rgb hex(unsigned v) { return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f}; }

Rgb piecewise(const Rgb* stops, int n, double t) {
  if (!(t >= 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  double x = t * (n - 1);
  int i = std::min(static_cast<int>(x), n - 2);
  float u = static_cast<float>(x - i);
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b)};
}
}  // namespace

Rgb viridis(double t) {
  // matplotlib's viridis sampled at nine points.
  static const Rgb stops[] = {hex(0x440154), hex(0x472c7a), hex(0x3b518b), hex(0x2c718e), hex(0x21908d),
                              hex(0x27ad81), hex(0x5cc863), hex(0xaadc32), hex(0xfde725)};
  return piecewise(stops, 9, t);
}

Rgb damage_map(double t) {
  static const Rgb stops[] = {hex(0xe4ecf4), hex(0xfde0a0), hex(0xf4a040), hex(0xd8452a), hex(0x7a0a12)};
  return piecewise(stops, 5, t);
}

Rgb field_map(ColourField f, double t) { return f == ColourField::damage ? damage_map(t) : viridis(t); }

Rgb fragment_colour(int id) {
  // Golden-ratio hue steps from a hash of the id: neighbouring ids differ.
  unsigned h = static_cast<unsigned>(id) * 2654435761u;
  h ^= h >> 15;
  double hue = std::fmod((h % 1000) / 1000.0 + 0.618033988749895 * id, 1.0);
  double s = 0.65, v = 0.92;
  double x = hue * 6.0;
  int k = static_cast<int>(x) % 6;
  double f = x - std::floor(x);
  double p = v * (1 - s), q = v * (1 - s * f), r = v * (1 - s * (1 - f));
  double c[6][3] = {{v, r, p}, {q, v, p}, {p, v, r}, {p, q, v}, {r, p, v}, {v, p, q}};
  return {static_cast<float>(c[k][0]), static_cast<float>(c[k][1]), static_cast<float>(c[k][2])};
}

std::vector<Rgb> body_colours(const SceneModel& scene, const RunFrame& frame, ColourField field, Range range,
                              DamageReduce reduce) {
  const int n = scene.body_count();
  std::vector<Rgb> c(n);
  auto values = body_values(scene, frame, field, reduce);
  int main = field == ColourField::fragment ? main_fragment([&] {
    std::vector<int> ids(n, -1);
    for (int i = 0; i < n; ++i)
      if (!std::isnan(values[i])) ids[i] = static_cast<int>(values[i]);
    return ids;
  }()) : -1;
  const double width = range.hi - range.lo;
  for (int i = 0; i < n; ++i) {
    switch (scene.roles[i]) {
      case BodyRole::ice_cover: c[i] = ice_cover_colour; continue;
      case BodyRole::structure: c[i] = structure_colour; continue;
      case BodyRole::ice: break;
    }
    if (field == ColourField::fragment) {
      int id = static_cast<int>(values[i]);
      c[i] = id == main ? ice_sheet_colour : fragment_colour(id);
    } else {
      c[i] = field_map(field, width > 0 ? (values[i] - range.lo) / width : 0.0);
    }
  }
  return c;
}

}  // namespace ice::render
