// Per-body fields that icerender colours by (ice bodies only; the ice cover
// and the structure have fixed colours).
#pragma once
#include <string>
#include <vector>

#include "icerender/scene.hpp"

namespace ice::render {

enum class ColourField { fragment, damage, speed, elevation };
// "fragment", "damage", "speed", "elevation"; ice::Error listing them otherwise.
ColourField parse_field(const std::string& name);
std::string field_name(ColourField f);
std::string field_label(ColourField f);  // with units, for the colour bar

struct Range {
  double lo = 0.0, hi = 1.0;
  bool operator==(const Range&) const = default;
};

// Connected components of the ice bodies over beams that are not fully
// broken (damage < 1). Each ice body gets the smallest body index of its
// component (stable while the component keeps its smallest member); other
// bodies get -1.
std::vector<int> fragment_ids(const SceneModel& scene, const std::vector<float>& beam_damage);
// The component with the most bodies (ties: smallest id) is the intact sheet.
int main_fragment(const std::vector<int>& ids);

// Per-body beam damage: the maximum (or mean) of the damage of its beams; 0
// for a body without beams.
enum class DamageReduce { max, mean };
std::vector<double> body_damage(const SceneModel& scene, const std::vector<float>& beam_damage,
                                DamageReduce reduce = DamageReduce::max);

// The field value of every body (NaN for non-ice bodies). For fragment: the
// fragment id. speed = |v| [m/s]; elevation = centroid z - water_z [m];
// damage in [0, 1].
std::vector<double> body_values(const SceneModel& scene, const RunFrame& frame, ColourField field,
                                DamageReduce reduce = DamageReduce::max);

// Range of a field over some frames: damage [0, 1]; speed [0, max];
// elevation [min, max]; a zero-width range is widened to stay drawable.
Range field_range(const SceneModel& scene, const std::vector<RunFrame>& frames, ColourField field,
                  DamageReduce reduce = DamageReduce::max);
// Same, accumulated one frame at a time (range_of(start) then extend).
struct RangeAccumulator {
  ColourField field;
  double lo = 1e300, hi = -1e300;
  void add(const SceneModel& scene, const RunFrame& frame, DamageReduce reduce = DamageReduce::max);
  Range range() const;
};

}  // namespace ice::render
