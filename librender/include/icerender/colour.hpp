// Colour maps and the colours of bodies.
#pragma once
#include <vector>

#include "icerender/fields.hpp"

namespace ice::render {

struct Rgb {
  float r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

Rgb viridis(double t);     // t in [0, 1], clamped (perceptually uniform; speed, elevation)
Rgb damage_map(double t);  // pale ice (0) -> orange -> dark red (1)
Rgb field_map(ColourField f, double t);
Rgb fragment_colour(int id);  // categorical, deterministic in id

inline constexpr Rgb ice_sheet_colour{0.80f, 0.88f, 0.95f};   // intact sheet (fragment view)
inline constexpr Rgb ice_cover_colour{0.86f, 0.87f, 0.89f};
inline constexpr Rgb structure_colour{0.62f, 0.64f, 0.68f};
inline constexpr Rgb water_colour{0.16f, 0.42f, 0.68f};

// The colour of every body: ice by the field (values mapped through range),
// the ice cover and structure fixed.
std::vector<Rgb> body_colours(const SceneModel& scene, const RunFrame& frame, ColourField field, Range range,
                              DamageReduce reduce = DamageReduce::max);

}  // namespace ice::render
