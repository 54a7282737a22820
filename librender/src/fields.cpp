#include "icerender/fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ice::render {

ColourField parse_field(const std::string& n) {
  if (n == "fragment") return ColourField::fragment;
  if (n == "damage") return ColourField::damage;
  if (n == "speed") return ColourField::speed;
  if (n == "elevation") return ColourField::elevation;
  throw Error("unknown colour field '" + n + "' (use fragment, damage, speed or elevation)");
}

std::string field_name(ColourField f) {
  switch (f) {
    case ColourField::fragment: return "fragment";
    case ColourField::damage: return "damage";
    case ColourField::speed: return "speed";
    case ColourField::elevation: return "elevation";
  }
  return "?";
}

std::string field_label(ColourField f) {
  switch (f) {
    case ColourField::fragment: return "fragment";
    case ColourField::damage: return "beam damage [-]";
    case ColourField::speed: return "speed [m/s]";
    case ColourField::elevation: return "elevation [m]";
  }
  return "?";
}

namespace {
int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}  // namespace

std::vector<int> fragment_ids(const SceneModel& scene, const std::vector<float>& damage) {
  const int n = scene.body_count();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t k = 0; k < scene.beams.size(); ++k) {
    if (k < damage.size() && !(damage[k] < 1.0f)) continue;  // fully broken
    int a = find_root(parent, scene.beams[k][0]), b = find_root(parent, scene.beams[k][1]);
    if (a == b) continue;
    // The smaller index becomes the root, so the root is the component's smallest body.
    if (a < b) parent[b] = a; else parent[a] = b;
  }
  std::vector<int> id(n, -1);
  for (int i = 0; i < n; ++i)
    if (scene.roles[i] == BodyRole::ice) id[i] = find_root(parent, i);
  return id;
}

int main_fragment(const std::vector<int>& ids) {
  std::vector<int> count(ids.size(), 0);
  for (int id : ids)
    if (id >= 0) ++count[id];
  int best = -1;
  for (size_t i = 0; i < count.size(); ++i)
    if (count[i] > 0 && (best < 0 || count[i] > count[best])) best = static_cast<int>(i);
  return best;
}

std::vector<double> body_damage(const SceneModel& scene, const std::vector<float>& damage, DamageReduce reduce) {
  const int n = scene.body_count();
  std::vector<double> value(n, 0.0);
  std::vector<int> count(n, 0);
  for (size_t k = 0; k < scene.beams.size() && k < damage.size(); ++k) {
    for (int end : scene.beams[k]) {
      double d = damage[k];
      if (reduce == DamageReduce::max) value[end] = std::max(value[end], d);
      else value[end] += d;
      ++count[end];
    }
  }
  if (reduce == DamageReduce::mean)
    for (int i = 0; i < n; ++i)
      if (count[i] > 0) value[i] /= count[i];
  return value;
}

std::vector<double> body_values(const SceneModel& scene, const RunFrame& f, ColourField field, DamageReduce reduce) {
  const int n = scene.body_count();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v(n, nan);
  if (field == ColourField::fragment) {
    auto id = fragment_ids(scene, f.beam_damage);
    for (int i = 0; i < n; ++i)
      if (id[i] >= 0) v[i] = id[i];
    return v;
  }
  std::vector<double> dmg;
  if (field == ColourField::damage) dmg = body_damage(scene, f.beam_damage, reduce);
  for (int i = 0; i < n; ++i) {
    if (scene.roles[i] != BodyRole::ice) continue;
    switch (field) {
      case ColourField::damage: v[i] = dmg[i]; break;
      case ColourField::speed: v[i] = f.velocity.empty() ? 0.0 : f.velocity[i].norm(); break;
      case ColourField::elevation: v[i] = f.position[i].z() - scene.water_z; break;
      default: break;
    }
  }
  return v;
}

void RangeAccumulator::add(const SceneModel& scene, const RunFrame& f, DamageReduce reduce) {
  if (field == ColourField::damage || field == ColourField::fragment) return;  // fixed ranges
  for (double x : body_values(scene, f, field, reduce)) {
    if (std::isnan(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

Range RangeAccumulator::range() const {
  if (field == ColourField::damage || field == ColourField::fragment) return {0.0, 1.0};
  if (lo > hi) return {0.0, 1.0};  // no ice bodies
  Range r{lo, hi};
  if (field == ColourField::speed) r.lo = 0.0;
  if (!(r.hi - r.lo > 1e-12 * std::max(1.0, std::abs(r.hi)))) {
    double pad = std::max(1e-3, 0.05 * std::abs(r.hi));
    r.hi = r.lo + pad;
    if (field == ColourField::elevation) { r.lo -= pad / 2; r.hi -= pad / 2; }
  }
  return r;
}

Range field_range(const SceneModel& scene, const std::vector<RunFrame>& frames, ColourField field,
                  DamageReduce reduce) {
  RangeAccumulator acc{field};
  for (const auto& f : frames) acc.add(scene, f, reduce);
  return acc.range();
}

}  // namespace ice::render
