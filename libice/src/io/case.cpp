// Case file: defaults, validation with "did you mean" hints, range checks,
// --set overrides, and the typed Case.
#include "ice/case.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ice/util/format.hpp"

namespace ice {

using nlohmann::json;

namespace {

// The single source of every default (docs/user-guide.md lists them with
// units). Floats are written with a decimal point so that their type is
// "number"; integers without, so that they must be whole numbers.
const char* const defaults_text = R"({
  "schema_version": 1,
  "name": "",
  "description": "",
  "ice": {"density": 930.0, "thickness": 0.045, "initial_heave": 0.0},
  "beams": {"youngs_modulus": 70.0e6, "poisson_ratio": 0.3, "damping_ratio": 0.75,
            "tensile_strength": 40.0e3, "shear_strength": 40.0e3, "fracture_energy": 18.0,
            "calibrate": false, "fracture": true},
  "contact": {"enabled": true, "normal_stiffness": 0.0, "contact_length": 0.0, "damping_ratio": 0.75,
              "normal_damping": 0.0, "plastic_limit": 40.0e3, "tangential_stiffness": 0.0,
              "tangential_damping": 0.0, "friction_ice_ice": 0.34, "friction_ice_structure": 0.07, "skin": 0.0,
              "overlap_refresh_steps": 1},
  "water": {"enabled": true, "density": 1000.0, "drag_coefficient": 1.0, "surface_z": 0.0},
  "gravity": 9.81,
  "time": {"dt": "auto", "safety_factor": 0.5, "duration": 330.0},
  "drive": {"enabled": true, "speed": 0.05, "direction": [-1.0, 0.0, 0.0], "band": 0.0, "region": ""},
  "hold": {"region": ""},
  "ice_cover": {"enabled": false, "gap": 0.0, "width": 1.0, "blocks": 1, "ahead": 0.0},
  "structures": [],
  "loads": [],
  "mesh": {"file": "", "shape": "rect", "width": 4.6, "length": 17.5, "radius": 0.0, "inner_radius": 0.0,
           "elements": 1422, "element_size": 0.0, "seed": 1, "lloyd_tolerance": 1.0e-3,
           "lloyd_max_iterations": 500},
  "output": {"frame_interval": 0.5, "load_interval": 0.01, "checkpoint_interval": 600.0,
             "flush_interval": 10.0, "vertex_positions": true}
})";

const char* const structure_defaults_text = R"({
  "inclined_plane": {"type": "inclined_plane", "name": "plane", "angle_deg": 50.0, "width": 0.0, "y": 0.0,
                     "gap": 0.01, "top": 0.5, "bottom": -0.5, "thickness": 0.1},
  "wall": {"type": "wall", "name": "wall", "width": 0.0, "y": 0.0, "gap": 0.01, "top": 0.5, "bottom": -0.5,
           "thickness": 0.1},
  "cone": {"type": "cone", "name": "cone", "angle_deg": 45.0, "waterline_radius": 1.0, "placement": "edge",
           "x": 0.0, "y": 0.0, "gap": 0.01, "top": 0.5, "bottom": -0.5, "segments": 32}
})";

const json& load_defaults() {
  static const json j = json::parse(R"({"region": "", "force": [0.0, 0.0, 0.0]})");
  return j;
}
const json& defaults() {
  static const json j = json::parse(defaults_text);
  return j;
}
const json& structure_defaults() {
  static const json j = json::parse(structure_defaults_text);
  return j;
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

void collect_paths(const json& j, const std::string& path, std::vector<std::string>& out) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out.push_back(join(path, it.key()));
    collect_paths(it.value(), join(path, it.key()), out);
  }
}

std::vector<std::string> all_paths() {
  std::vector<std::string> out;
  collect_paths(defaults(), "", out);
  for (auto it = structure_defaults().begin(); it != structure_defaults().end(); ++it)
    for (auto k = it.value().begin(); k != it.value().end(); ++k) out.push_back("structures.N." + k.key());
  for (auto k = load_defaults().begin(); k != load_defaults().end(); ++k) out.push_back("loads.N." + k.key());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string last_segment(const std::string& p) {
  const auto k = p.rfind('.');
  return k == std::string::npos ? p : p.substr(k + 1);
}

class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& msg) const { throw Error(source_ + ": " + msg); }

  void unknown_key(const std::string& path, const std::string& key, const json& allowed) const {
    // Nearest sibling first, then the nearest key anywhere in the schema.
    std::string best;
    int best_d = 1 << 30;
    const int limit = std::max<int>(2, static_cast<int>(key.size()) / 3);
    for (auto it = allowed.begin(); it != allowed.end(); ++it) {
      int d = edit_distance(key, it.key());
      // A key that is the start of a valid one ("angle" for "angle_deg") is close too.
      if (key.size() >= 3 && it.key().rfind(key, 0) == 0) d = std::min(d, limit);
      if (d < best_d) best_d = d, best = it.key();
    }
    std::string hint;
    if (!best.empty() && best_d <= limit) {
      hint = "did you mean '" + join(path, best) + "'?";
    } else {
      std::string gbest;
      int gd = 1 << 30;
      for (const auto& p : all_paths()) {
        const int d = edit_distance(key, last_segment(p));
        if (d < gd) gd = d, gbest = p;
      }
      if (!gbest.empty() && gd <= limit) {
        hint = "did you mean '" + gbest + "'?";
      } else {
        hint = "valid keys here:";
        for (auto it = allowed.begin(); it != allowed.end(); ++it) hint += " " + it.key();
      }
    }
    fail("unknown key '" + join(path, key) + "'; " + hint);
  }

  // Checks the user's JSON against the defaults' shape and types.
  void check(const json& user, const json& def, const std::string& path) const {
    if (def.is_object()) {
      if (!user.is_object()) fail("key '" + path + "' must be an object {...}");
      for (auto it = user.begin(); it != user.end(); ++it) {
        if (!def.contains(it.key())) unknown_key(path, it.key(), def);
        check(it.value(), def[it.key()], join(path, it.key()));
      }
      return;
    }
    if (path == "loads") {
      if (!user.is_array()) fail("key 'loads' must be a list [...]");
      for (size_t i = 0; i < user.size(); ++i) check(user[i], load_defaults(), "loads." + std::to_string(i));
      return;
    }
    if (def.is_array() && path != "structures") {  // a fixed-length vector of numbers
      if (!user.is_array() || user.size() != def.size() ||
          !std::all_of(user.begin(), user.end(), [](const json& v) { return v.is_number(); }))
        fail("key '" + path + "' must be a list of " + std::to_string(def.size()) + " numbers");
      return;
    }
    if (def.is_array()) {  // structures
      if (!user.is_array()) fail("key '" + path + "' must be a list [...]");
      for (size_t i = 0; i < user.size(); ++i) {
        const std::string p = join(path, std::to_string(i));
        const json& u = user[i];
        if (!u.is_object()) fail("key '" + p + "' must be an object {...}");
        if (!u.contains("type") || !u["type"].is_string())
          fail("key '" + p + ".type' is missing; one of: inclined_plane, wall, cone");
        const std::string type = u["type"];
        if (!structure_defaults().contains(type)) {
          std::string best = "inclined_plane";
          int bd = 1 << 30;
          for (auto it = structure_defaults().begin(); it != structure_defaults().end(); ++it)
            if (int d = edit_distance(type, it.key()); d < bd) bd = d, best = it.key();
          fail("key '" + p + ".type' = '" + type + "' is not a structure type (inclined_plane, wall, cone); did you mean '" +
               best + "'?");
        }
        check(u, structure_defaults()[type], p);
      }
      return;
    }
    if (path == "time.dt") {
      if (user.is_string() && user == "auto") return;
      if (!user.is_number()) fail("key 'time.dt' must be a number [s] or \"auto\"");
      return;
    }
    if (def.is_boolean() && !user.is_boolean()) fail("key '" + path + "' must be true or false");
    if (def.is_string() && !user.is_string()) fail("key '" + path + "' must be a string");
    if (def.is_number_float() && !user.is_number()) fail("key '" + path + "' must be a number");
    if (def.is_number_integer()) {
      if (!user.is_number()) fail("key '" + path + "' must be a whole number");
      const double v = user.get<double>();
      if (std::floor(v) != v) fail("key '" + path + "' must be a whole number, not " + user.dump());
    }
  }

  // Typed access with range checks on the resolved case.
  double number(const json& j, const std::string& path) const { return at(j, path).get<double>(); }
  double positive(const json& j, const std::string& path, const char* what) const {
    const double v = number(j, path);
    if (!(v > 0) || !std::isfinite(v)) fail("key '" + path + "' = " + fmt(v) + " is out of range: " + what + " must be > 0");
    return v;
  }
  double non_negative(const json& j, const std::string& path, const char* what) const {
    const double v = number(j, path);
    if (!(v >= 0) || !std::isfinite(v)) fail("key '" + path + "' = " + fmt(v) + " is out of range: " + what + " must be >= 0");
    return v;
  }
  double in_range(const json& j, const std::string& path, double lo, bool lo_open, double hi, bool hi_open,
                  const char* what) const {
    const double v = number(j, path);
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (!ok)
      fail("key '" + path + "' = " + fmt(v) + " is out of range: " + what + " must be in " + (lo_open ? "(" : "[") +
           fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]"));
    return v;
  }
  double finite(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (!std::isfinite(v)) fail("key '" + path + "' must be finite");
    return v;
  }
  int integer(const json& j, const std::string& path, int lo, const char* what) const {
    const double v = number(j, path);
    if (v < lo || v > 2e9) fail("key '" + path + "' = " + fmt(v) + " is out of range: " + what + " must be >= " + std::to_string(lo));
    return static_cast<int>(v);
  }
  static const json& at(const json& j, const std::string& path) {
    const json* p = &j;
    std::stringstream ss(path);
    std::string part;
    while (std::getline(ss, part, '.')) {
      if (p->is_array()) p = &(*p)[std::stoul(part)];
      else p = &(*p)[part];
    }
    return *p;
  }

 private:
  std::string source_;
};

// Defaults overlaid with the user's values (objects merged, the structure
// list replaced element-wise by each type's defaults plus the user's keys).
json resolve(const json& user) {
  json out = defaults();
  for (auto it = user.begin(); it != user.end(); ++it) {
    if (it.key() == "loads") {
      json list = json::array();
      for (const auto& l : it.value()) {
        json e = load_defaults();
        for (auto k = l.begin(); k != l.end(); ++k) e[k.key()] = k.value();
        list.push_back(e);
      }
      out["loads"] = list;
    } else if (it.key() == "structures") {
      json list = json::array();
      for (const auto& s : it.value()) {
        json e = structure_defaults()[s["type"].get<std::string>()];
        for (auto k = s.begin(); k != s.end(); ++k) e[k.key()] = k.value();
        list.push_back(e);
      }
      out["structures"] = list;
    } else if (it.value().is_object()) {
      for (auto k = it.value().begin(); k != it.value().end(); ++k) out[it.key()][k.key()] = k.value();
    } else {
      out[it.key()] = it.value();
    }
  }
  return out;
}

void apply_set(json& user, const std::string& set, const Checker& c) {
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0) c.fail("--set '" + set + "' must look like key.path=value");
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::exception&) {
    value = text;  // a plain string
  }
  json* p = &user;
  std::stringstream ss(key);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& k = parts[i];
    if (k.empty()) c.fail("--set '" + set + "': empty key segment");
    const bool last = i + 1 == parts.size();
    if (p->is_array()) {
      if (!std::all_of(k.begin(), k.end(), ::isdigit)) c.fail("--set '" + set + "': '" + k + "' must be a list index");
      const size_t idx = std::stoul(k);
      if (idx >= p->size()) c.fail("--set '" + set + "': the list has " + std::to_string(p->size()) + " entries");
      p = &(*p)[idx];
    } else {
      if (!p->is_object()) c.fail("--set '" + set + "': '" + k + "' is inside a value that is not an object");
      if (!last && !p->contains(k)) {
        // Create the parent: a list when indexed (then empty, so the index fails), else an object.
        const std::string& next = parts[i + 1];
        const bool index = !next.empty() && std::all_of(next.begin(), next.end(), ::isdigit);
        (*p)[k] = index ? json::array() : json::object();
      }
      p = &(*p)[k];
    }
    if (last) *p = value;
  }
}

}  // namespace

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string case_defaults() { return defaults().dump(2); }

Case parse_case(const std::string& json_text, const std::vector<std::string>& sets, const std::string& base_dir,
                const std::string& source_name) {
  const Checker c(source_name);
  json user;
  try {
    user = json::parse(json_text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto k = what.find("parse error");
    c.fail("not valid JSON: " + (k == std::string::npos ? what : what.substr(k)));
  }
  if (!user.is_object()) c.fail("the case must be a JSON object {...}");
  for (const auto& s : sets) apply_set(user, s, c);
  c.check(user, defaults(), "");
  json r = resolve(user);
  if (r["schema_version"].get<double>() != case_schema_version)
    c.fail("key 'schema_version' = " + r["schema_version"].dump() + " is not supported (this icesim reads " +
           std::to_string(case_schema_version) + ")");

  Case k;
  k.source_path = source_name;
  k.name = r["name"];
  k.ice_density = c.positive(r, "ice.density", "ice density [kg/m^3]");
  k.ice_thickness = c.positive(r, "ice.thickness", "ice thickness [m]");
  k.initial_heave = c.finite(r, "ice.initial_heave");
  if (std::abs(k.initial_heave) >= k.ice_thickness) c.fail("key 'ice.initial_heave' must be smaller than the ice thickness");
  k.gravity = c.non_negative(r, "gravity", "gravity [m/s^2]");

  BeamMaterial& b = k.beams;
  b.youngs_modulus = c.positive(r, "beams.youngs_modulus", "Young's modulus [Pa]");
  b.poisson_ratio = c.in_range(r, "beams.poisson_ratio", 0.0, false, 0.5, true, "Poisson's ratio");
  b.damping_ratio = c.non_negative(r, "beams.damping_ratio", "damping ratio");
  b.tensile_strength = c.positive(r, "beams.tensile_strength", "tensile strength [Pa]");
  b.shear_strength = c.positive(r, "beams.shear_strength", "shear strength [Pa]");
  b.fracture_energy = c.positive(r, "beams.fracture_energy", "fracture energy [J/m^2]");
  b.calibrate = r["beams"]["calibrate"];
  k.fracture = r["beams"]["fracture"];

  ContactParams& ct = k.contact;
  k.contact_enabled = r["contact"]["enabled"];
  ct.normal_stiffness = c.non_negative(r, "contact.normal_stiffness", "normal stiffness [N/m^3] (0: derived)");
  ct.contact_length = c.non_negative(r, "contact.contact_length", "contact length [m] (0: ice thickness)");
  ct.damping_ratio = c.non_negative(r, "contact.damping_ratio", "damping ratio");
  ct.normal_damping = c.non_negative(r, "contact.normal_damping", "normal damping [N s/m^3] (0: from damping ratio)");
  ct.plastic_limit = c.positive(r, "contact.plastic_limit", "plastic limit [Pa]");
  ct.tangential_stiffness = c.non_negative(r, "contact.tangential_stiffness", "tangential stiffness [N/m] (0: derived)");
  ct.tangential_damping = c.non_negative(r, "contact.tangential_damping", "tangential damping [N s/m] (0: from damping ratio)");
  ct.friction_ice_ice = c.non_negative(r, "contact.friction_ice_ice", "friction coefficient");
  ct.friction_ice_structure = c.non_negative(r, "contact.friction_ice_structure", "friction coefficient");
  ct.skin = c.non_negative(r, "contact.skin", "Verlet skin [m] (0: derived)");
  ct.overlap_refresh_steps = c.integer(r, "contact.overlap_refresh_steps", 1, "steps between exact overlaps");

  WaterParams& w = k.water;
  w.enabled = r["water"]["enabled"];
  w.density = c.positive(r, "water.density", "water density [kg/m^3]");
  w.drag_coefficient = c.non_negative(r, "water.drag_coefficient", "drag coefficient");
  w.surface_z = c.finite(r, "water.surface_z");
  if (w.enabled && k.ice_density >= w.density)
    c.fail("key 'ice.density' = " + fmt(k.ice_density) + " is out of range: ice must be lighter than water.density = " +
           fmt(w.density) + " to float");

  if (r["time"]["dt"].is_string()) {
    k.dt = 0.0;
  } else {
    k.dt = c.positive(r, "time.dt", "time step [s]");
  }
  k.safety_factor = c.in_range(r, "time.safety_factor", 0.0, true, 1.0, false, "safety factor");
  k.duration = c.positive(r, "time.duration", "duration [s]");

  k.drive.enabled = r["drive"]["enabled"];
  k.drive.speed = c.non_negative(r, "drive.speed", "pushing speed [m/s]");
  k.drive.band = c.non_negative(r, "drive.band", "driven band [m]");
  k.drive.region = r["drive"]["region"];
  {
    const auto d = r["drive"]["direction"];
    k.drive.direction = Vec3(d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
    if (!(k.drive.direction.norm() > 0) || !std::isfinite(k.drive.direction.norm()))
      c.fail("key 'drive.direction' must be a non-zero vector");
    k.drive.direction.normalize();
  }
  k.hold_region = r["hold"]["region"];

  k.ice_cover.enabled = r["ice_cover"]["enabled"];
  k.ice_cover.gap = c.non_negative(r, "ice_cover.gap", "gap [m] (0: ice thickness)");
  k.ice_cover.width = c.positive(r, "ice_cover.width", "cover width [m]");
  k.ice_cover.blocks = c.integer(r, "ice_cover.blocks", 1, "blocks per side");
  k.ice_cover.ahead = c.non_negative(r, "ice_cover.ahead", "reach past the sheet's edge [m]");

  for (size_t i = 0; i < r["structures"].size(); ++i) {
    const std::string p = "structures." + std::to_string(i);
    const json& s = r["structures"][i];
    StructureSpec st;
    const std::string type = s["type"];
    st.type = type == "inclined_plane" ? StructureType::inclined_plane
              : type == "wall"         ? StructureType::wall
                                       : StructureType::cone;
    st.name = s["name"];
    if (st.name.empty()) c.fail("key '" + p + ".name' must not be empty");
    for (const auto& other : k.structures)
      if (other.name == st.name) c.fail("key '" + p + ".name' = '" + st.name + "' is used twice; structure names must differ");
    st.y = c.finite(r, p + ".y");
    st.gap = c.non_negative(r, p + ".gap", "gap [m]");
    st.top = c.finite(r, p + ".top");
    st.bottom = c.finite(r, p + ".bottom");
    if (!(st.top > st.bottom)) c.fail("key '" + p + ".top' must be above '" + p + ".bottom'");
    if (st.type != StructureType::cone) {
      st.width = c.non_negative(r, p + ".width", "width [m] (0: sheet width)");
      st.thickness = c.positive(r, p + ".thickness", "thickness [m]");
    }
    if (st.type == StructureType::inclined_plane)
      st.angle_deg = c.in_range(r, p + ".angle_deg", 0.0, true, 90.0, true, "slope angle [deg]");
    if (st.type == StructureType::cone) {
      st.angle_deg = c.in_range(r, p + ".angle_deg", 0.0, true, 90.0, true, "cone angle [deg]");
      st.waterline_radius = c.positive(r, p + ".waterline_radius", "waterline radius [m]");
      const std::string placement = s["placement"];
      if (placement != "edge" && placement != "centred")
        c.fail("key '" + p + ".placement' = '" + placement + "' must be \"edge\" or \"centred\"");
      st.centred = placement == "centred";
      st.x = c.finite(r, p + ".x");
      st.segments = c.integer(r, p + ".segments", 8, "facets");
      // The narrow end must stay a real radius at the top (upward-breaking cone).
      if (st.waterline_radius - st.top / std::tan(st.angle_deg * pi / 180) <= 0)
        c.fail("key '" + p + ".top' is above the cone's apex (waterline_radius x tan(angle_deg))");
    }
    k.structures.push_back(st);
  }

  for (size_t i = 0; i < r["loads"].size(); ++i) {
    const std::string p = "loads." + std::to_string(i);
    LoadSpec l;
    l.region = r["loads"][i]["region"];
    if (l.region.empty()) c.fail("key '" + p + ".region' must name the loaded cells (a mesh region or a predicate)");
    const auto& f = r["loads"][i]["force"];
    l.force = Vec3(f[0].get<double>(), f[1].get<double>(), f[2].get<double>());
    if (!std::isfinite(l.force.norm())) c.fail("key '" + p + ".force' must be finite");
    k.loads.push_back(l);
  }

  MeshSpec& m = k.mesh;
  m.file = r["mesh"]["file"];
  if (!m.file.empty()) {
    std::filesystem::path f(m.file);
    if (f.is_relative()) f = std::filesystem::path(base_dir) / f;
    m.file = std::filesystem::absolute(f).lexically_normal().string();
    r["mesh"]["file"] = m.file;
  }
  m.shape = r["mesh"]["shape"];
  if (m.shape != "rect" && m.shape != "disc" && m.shape != "ring")
    c.fail("key 'mesh.shape' = '" + m.shape + "' must be rect, disc or ring");
  if (m.file.empty()) {
    if (m.shape == "rect") {
      m.width = c.positive(r, "mesh.width", "sheet width [m]");
      m.length = c.positive(r, "mesh.length", "sheet length [m]");
    } else {
      m.radius = c.positive(r, "mesh.radius", "outer radius [m]");
      if (m.shape == "ring") {
        m.inner_radius = c.positive(r, "mesh.inner_radius", "inner radius [m]");
        if (m.inner_radius >= m.radius) c.fail("key 'mesh.inner_radius' must be below 'mesh.radius'");
      }
    }
  }
  m.options.thickness = k.ice_thickness;
  m.options.elements = c.integer(r, "mesh.elements", 0, "element count");
  m.options.element_size = c.non_negative(r, "mesh.element_size", "element size [m]");
  if (m.file.empty() && m.options.elements == 0 && m.options.element_size == 0)
    c.fail("key 'mesh.elements' or 'mesh.element_size' must be > 0 to generate a mesh");
  m.options.seed = static_cast<std::uint64_t>(c.integer(r, "mesh.seed", 0, "seed"));
  m.options.lloyd_tolerance = c.positive(r, "mesh.lloyd_tolerance", "Lloyd tolerance");
  m.options.lloyd_max_iterations = c.integer(r, "mesh.lloyd_max_iterations", 0, "Lloyd iterations");

  OutputSpec& o = k.output;
  o.frame_interval = c.positive(r, "output.frame_interval", "frame interval [s]");
  o.load_interval = c.positive(r, "output.load_interval", "load interval [s]");
  o.checkpoint_interval = c.non_negative(r, "output.checkpoint_interval", "checkpoint interval [s]");
  o.flush_interval = c.positive(r, "output.flush_interval", "flush interval [s]");
  o.vertex_positions = r["output"]["vertex_positions"];

  k.resolved_json = r.dump(2);
  return k;
}

Case load_case(const std::string& path, const std::vector<std::string>& sets) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read case file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  return parse_case(ss.str(), sets, dir, path);
}

}  // namespace ice
