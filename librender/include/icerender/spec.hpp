// The render spec: everything that decides how frames look. Read from a JSON
// file (--spec), overridden by command-line options, and written resolved
// (camera and colour range filled in) beside the frames as render.json.
//
// JSON keys (all optional):
//   "width", "height"   image size [px] (default 1280 x 720)
//   "size"              print size instead: "120x80mm", "12x8cm" or "4.7x3.1in",
//                       converted to pixels at "dpi"
//   "dpi"               output resolution [dots per inch] (default 96): text,
//                       lines and edges are sized for it, and the PNG records it
//   "font_pt"           text size [pt] (default 9)
//   "camera"            "iso" | "side" | "top" | "edge" | "interaction", or
//                       {"eye": [x,y,z], "target": [x,y,z], "up": [x,y,z], "fov_deg": 30} [m, degrees]
//   "colour"            "fragment" | "damage" | "speed" | "elevation" ("color" accepted)
//   "damage"            "max" | "mean": a body's damage from its beams'
//   "range"             [lo, hi] in the field's units, or "series" (default:
//                       the range over all frames of the sequence)
//   "edges", "labels", "colour_bar", "inset"   booleans (inset: the F-L record)
//   "samples"           multisampling: 1, 4, or 0 = auto (4 up to 10 000 bodies, else 1:
//                       4x costs about 2.5x the time on llvmpipe; edges are anti-aliased anyway)
#pragma once
#include <optional>
#include <string>

#include "icerender/camera.hpp"
#include "icerender/fields.hpp"

namespace ice::render {

struct RenderSpec {
  int width = 1280, height = 720;
  double dpi = 96.0;     // [dots per inch]
  double font_pt = 9.0;  // [pt]
  // Preset name, "custom" (then custom_camera), or "" for the default:
  // interaction for a sequence of peak events, iso otherwise.
  std::string camera;
  Camera custom_camera;
  ColourField colour = ColourField::fragment;
  DamageReduce damage = DamageReduce::max;
  std::optional<Range> range;  // manual; empty = series-wide
  bool edges = true, labels = true, colour_bar = true, inset = false;
  int samples = 0;  // 0: auto (resolved_samples)
};

// The multisampling used for a scene: spec.samples, or for auto 4 up to
// 10 000 bodies and 1 above.
int resolved_samples(const RenderSpec& spec, int body_count);

// A print size "WxHmm", "WxHcm" or "WxHin" (e.g. "120x80mm") in pixels at
// `dpi`, rounded to the nearest pixel; ice::Error naming the text otherwise.
struct PixelSize {
  int width = 0, height = 0;
};
PixelSize print_size_pixels(const std::string& size, double dpi);

// Parses spec JSON text; `where` names the source in error messages.
// Unknown keys and wrong types are ice::Error.
RenderSpec parse_spec(const std::string& json_text, const std::string& where);
RenderSpec read_spec(const std::string& path);
// Checks sizes and values; ice::Error naming the first bad one.
void validate(const RenderSpec& spec);

}  // namespace ice::render
