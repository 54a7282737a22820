#include "icerender/spec.hpp"
#include "ice/util/format.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace ice::render {

namespace {
using nlohmann::json;

Vec3 vec3(const json& j, const std::string& where, const char* key) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw Error(where + ": camera." + key + " must be [x, y, z] in metres");
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

bool boolean(const json& j, const std::string& where, const std::string& key) {
  if (!j.is_boolean()) throw Error(where + ": '" + key + "' must be true or false");
  return j.get<bool>();
}
}  // namespace

RenderSpec parse_spec(const std::string& text, const std::string& where) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw Error(where + ": not valid JSON");
  if (!j.is_object()) throw Error(where + ": a render spec must be a JSON object");
  RenderSpec s;
  std::string size;
  static const std::set<std::string> known = {"width", "height", "size", "dpi", "font_pt", "camera", "colour", "color", "damage", "range",
                                              "edges", "labels", "colour_bar", "inset", "samples",
                                              // written by icerender into render.json; ignored when read back
                                              "frames", "resolved", "tool"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (!known.count(k))
      throw Error(where + ": unknown key '" + k +
                  "' (known: width, height, size, dpi, font_pt, camera, colour, damage, range, edges, labels, colour_bar, inset, samples)");
    if (k == "width" || k == "height" || k == "samples") {
      if (!v.is_number_integer()) throw Error(where + ": '" + k + "' must be an integer");
      (k == "width" ? s.width : k == "height" ? s.height : s.samples) = v.get<int>();
    } else if (k == "size") {
      if (!v.is_string()) throw Error(where + ": 'size' must be a string such as \"120x80mm\"");
      size = v.get<std::string>();
    } else if (k == "dpi" || k == "font_pt") {
      if (!v.is_number()) throw Error(where + ": '" + k + "' must be a number");
      (k == "dpi" ? s.dpi : s.font_pt) = v.get<double>();
    } else if (k == "camera") {
      if (v.is_string()) {
        s.camera = v.get<std::string>();
        parse_preset(s.camera);
      } else if (v.is_object()) {
        s.camera = "custom";
        for (auto c = v.begin(); c != v.end(); ++c) {
          if (c.key() == "eye") s.custom_camera.eye = vec3(c.value(), where, "eye");
          else if (c.key() == "target") s.custom_camera.target = vec3(c.value(), where, "target");
          else if (c.key() == "up") s.custom_camera.up = vec3(c.value(), where, "up");
          else if (c.key() == "fov_deg" && c.value().is_number()) s.custom_camera.fov_deg = c.value().get<double>();
          else if (c.key() == "preset") continue;  // as written in render.json
          else throw Error(where + ": unknown or bad camera key '" + c.key() + "' (eye, target, up, fov_deg)");
        }
        if (v.contains("preset") && v["preset"].is_string() && v["preset"] != "custom") {
          s.camera = v["preset"].get<std::string>();
          parse_preset(s.camera);
        } else if (!v.contains("eye") || !v.contains("target")) {
          throw Error(where + ": a custom camera needs eye and target (and optionally up, fov_deg)");
        }
      } else {
        throw Error(where + ": 'camera' must be a preset name or {eye, target, up, fov_deg}");
      }
    } else if (k == "colour" || k == "color") {
      if (!v.is_string()) throw Error(where + ": '" + k + "' must be a string");
      s.colour = parse_field(v.get<std::string>());
    } else if (k == "damage") {
      if (v == "max") s.damage = DamageReduce::max;
      else if (v == "mean") s.damage = DamageReduce::mean;
      else throw Error(where + ": 'damage' must be \"max\" or \"mean\"");
    } else if (k == "range") {
      if (v.is_string() && v == "series") s.range.reset();
      else if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number())
        s.range = Range{v[0].get<double>(), v[1].get<double>()};
      else throw Error(where + ": 'range' must be [lo, hi] or \"series\"");
    } else if (k == "edges") s.edges = boolean(v, where, k);
    else if (k == "labels") s.labels = boolean(v, where, k);
    else if (k == "colour_bar") s.colour_bar = boolean(v, where, k);
    else if (k == "inset") s.inset = boolean(v, where, k);
  }
  if (!size.empty()) {
    if (j.contains("width") || j.contains("height")) throw Error(where + ": give either 'size' or 'width'/'height'");
    if (!(s.dpi > 0)) throw Error(where + ": 'dpi' must be positive");
    PixelSize px = print_size_pixels(size, s.dpi);
    s.width = px.width;
    s.height = px.height;
  }
  validate(s);
  return s;
}

PixelSize print_size_pixels(const std::string& text, double dpi) {
  const std::string hint = "size '" + text + "': give WIDTHxHEIGHT with a unit mm, cm or in (e.g. 120x80mm)";
  const size_t x = text.find('x');
  if (x == std::string::npos) throw Error(hint);
  size_t unit = text.size();
  while (unit > x && std::isalpha(static_cast<unsigned char>(text[unit - 1]))) --unit;
  const std::string u = text.substr(unit);
  const double per_inch = u == "mm" ? 25.4 : u == "cm" ? 2.54 : u == "in" ? 1.0 : 0.0;
  if (per_inch == 0.0) throw Error(hint);
  auto number = [&](const std::string& t) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !(v > 0) || !std::isfinite(v)) throw Error(hint);
    return v;
  };
  const double w = number(text.substr(0, x)), h = number(text.substr(x + 1, unit - x - 1));
  if (!(dpi > 0)) throw Error("dpi must be positive");
  return {static_cast<int>(std::lround(w / per_inch * dpi)), static_cast<int>(std::lround(h / per_inch * dpi))};
}

RenderSpec read_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read render spec '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_spec(ss.str(), path);
}

int resolved_samples(const RenderSpec& spec, int body_count) {
  if (spec.samples > 0) return spec.samples;
  return body_count <= 10000 ? 4 : 1;
}

void validate(const RenderSpec& s) {
  if (s.width < 16 || s.height < 16 || s.width > 8192 || s.height > 8192)
    throw Error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " out of range (16..8192 px)");
  if (!(s.dpi >= 10 && s.dpi <= 2400)) throw Error("dpi " + fmt(s.dpi) + " out of range (10..2400 dots per inch)");
  if (!(s.font_pt >= 2 && s.font_pt <= 72)) throw Error("font size " + fmt(s.font_pt) + " pt out of range (2..72 pt)");
  if (s.samples != 0 && s.samples != 1 && s.samples != 4) throw Error("samples must be 1, 4 or 0 (auto)");
  if (s.range && !(s.range->hi > s.range->lo))
    throw Error("colour range [" + fmt(s.range->lo) + ", " + fmt(s.range->hi) +
                "] is empty (need lo < hi)");
  if (s.camera == "custom") {
    const Camera& c = s.custom_camera;
    if (!((c.target - c.eye).norm() > 0)) throw Error("camera eye and target coincide");
    if (!((c.target - c.eye).cross(c.up).norm() > 1e-9 * (c.target - c.eye).norm() * c.up.norm()))
      throw Error("camera up is parallel to the view direction (or zero)");
    if (!(c.fov_deg > 1 && c.fov_deg < 170)) throw Error("camera fov_deg must be in (1, 170) degrees");
  } else if (!s.camera.empty()) {
    parse_preset(s.camera);
  }
}

}  // namespace ice::render
