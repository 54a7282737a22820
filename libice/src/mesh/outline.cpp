// Sheet outlines: constructors, validation and polygon files.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "ice/mesh.hpp"
#include "mesh/cell_polygon.hpp"

namespace ice {

using mesh_detail::cross;
using mesh_detail::num;
using mesh_detail::signed_area;

Outline rect_outline(double width, double length) {
  if (!(width > 0) || !std::isfinite(width)) throw Error("sheet width must be positive (got " + num(width) + " m)");
  if (!(length > 0) || !std::isfinite(length)) throw Error("sheet length must be positive (got " + num(length) + " m)");
  Outline o;
  o.outer = {Vec2(0, -width / 2), Vec2(length, -width / 2), Vec2(length, width / 2), Vec2(0, width / 2)};
  return o;
}

static std::vector<Vec2> circle(double r, int segments, bool ccw) {
  std::vector<Vec2> v;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * pi * k / segments;
    v.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  if (!ccw) std::reverse(v.begin(), v.end());
  return v;
}

Outline disc_outline(double radius, int segments) {
  if (!(radius > 0) || !std::isfinite(radius)) throw Error("disc radius must be positive (got " + num(radius) + " m)");
  if (segments < 8) throw Error("a disc needs at least 8 segments");
  Outline o;
  o.outer = circle(radius, segments, true);
  return o;
}

Outline ring_outline(double inner_radius, double outer_radius, int segments) {
  if (!(inner_radius > 0) || !std::isfinite(inner_radius))
    throw Error("ring inner radius must be positive (got " + num(inner_radius) + " m)");
  if (!(outer_radius > inner_radius) || !std::isfinite(outer_radius))
    throw Error("ring outer radius must be larger than the inner radius");
  if (segments < 8) throw Error("a ring needs at least 8 segments");
  Outline o;
  o.outer = circle(outer_radius, segments, true);
  o.holes.push_back(circle(inner_radius, segments, false));
  return o;
}

Outline polygon_outline(std::vector<Vec2> vertices) {
  Outline o;
  if (vertices.size() >= 2 && vertices.front() == vertices.back()) vertices.pop_back();  // closed list
  if (signed_area(vertices) < 0) std::reverse(vertices.begin(), vertices.end());
  o.outer = std::move(vertices);
  validate_outline(o);
  return o;
}

namespace {

std::vector<Vec2> pairs_from_json(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array()) throw Error("'" + path + "': vertices must be a JSON array of [x, y] pairs");
  std::vector<Vec2> v;
  for (const auto& p : j) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw Error("'" + path + "': vertex " + std::to_string(v.size()) + " is not an [x, y] pair of numbers");
    v.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return v;
}

}  // namespace

Outline read_polygon_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read polygon file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw Error("polygon file '" + path + "' is empty");
  std::vector<Vec2> v;
  if (text[first] == '[' || text[first] == '{') {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const std::exception& e) {
      throw Error("'" + path + "' is not valid JSON: " + e.what());
    }
    if (j.is_object()) {
      if (!j.contains("vertices")) throw Error("'" + path + "': expected a \"vertices\" array");
      j = j["vertices"];
    }
    v = pairs_from_json(j, path);
  } else {
    std::istringstream lines(text);
    std::string line;
    int lineno = 0;
    while (std::getline(lines, line)) {
      ++lineno;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      std::replace(line.begin(), line.end(), ',', ' ');
      std::replace(line.begin(), line.end(), ';', ' ');
      std::istringstream ls(line);
      std::string a, b, extra;
      if (!(ls >> a)) continue;
      if (!(ls >> b) || (ls >> extra))
        throw Error("'" + path + "' line " + std::to_string(lineno) + ": expected two numbers x, y");
      try {
        size_t ia = 0, ib = 0;
        const double x = std::stod(a, &ia), y = std::stod(b, &ib);
        if (ia != a.size() || ib != b.size()) throw std::invalid_argument("trailing");
        v.emplace_back(x, y);
      } catch (const std::exception&) {
        if (v.empty() && lineno == 1) continue;  // a header line
        throw Error("'" + path + "' line " + std::to_string(lineno) + ": expected two numbers x, y");
      }
    }
  }
  try {
    return polygon_outline(std::move(v));
  } catch (const Error& e) {
    throw Error("'" + path + "': " + e.what());
  }
}

namespace {

int orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d = cross(b - a, c - a);
  return (d > 0) - (d < 0);
}
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

void check_simple(const std::vector<Vec2>& v, const std::string& what) {
  const size_t n = v.size();
  if (n < 3) throw Error(what + " needs at least 3 vertices (got " + std::to_string(n) + ")");
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(v[k].x()) || !std::isfinite(v[k].y()))
      throw Error(what + " vertex " + std::to_string(k) + " is not a finite number");
    if (v[k] == v[(k + 1) % n]) throw Error(what + " vertex " + std::to_string(k) + " is repeated");
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const Vec2 &a = v[i], &b = v[(i + 1) % n], &c = v[j], &d = v[(j + 1) % n];
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Vec2& shared = (j == i + 1) ? b : a;
        const Vec2& p = (j == i + 1) ? a : b;
        const Vec2& q = (j == i + 1) ? d : c;
        if (orient(p, shared, q) == 0 && (p - shared).dot(q - shared) > 0)
          throw Error(what + " is self-intersecting (edges " + std::to_string(i) + " and " + std::to_string(j) + " overlap)");
        continue;
      }
      if (segments_intersect(a, b, c, d))
        throw Error(what + " is self-intersecting (edges " + std::to_string(i) + " and " + std::to_string(j) + " cross)");
    }
  if (!(std::abs(signed_area(v)) > 0)) throw Error(what + " has zero area");
}

}  // namespace

void validate_outline(const Outline& o) {
  check_simple(o.outer, "outline");
  if (signed_area(o.outer) < 0) throw Error("outline must be counter-clockwise");
  for (size_t j = 0; j < o.holes.size(); ++j) {
    const std::string name = "hole " + std::to_string(j);
    const auto& h = o.holes[j];
    check_simple(h, name);
    if (signed_area(h) > 0) throw Error(name + " must be clockwise");
    std::vector<Vec2> ccw(h.rbegin(), h.rend());
    if (!mesh_detail::is_convex_ccw(ccw, 1e-12)) throw Error(name + " must be convex");
    // Strictly inside the outer polygon and apart from other holes.
    for (size_t a = 0; a < h.size(); ++a)
      for (size_t b = 0; b < o.outer.size(); ++b)
        if (segments_intersect(h[a], h[(a + 1) % h.size()], o.outer[b], o.outer[(b + 1) % o.outer.size()]))
          throw Error(name + " touches the outline");
    Outline outer_only;
    outer_only.outer = o.outer;
    for (const auto& p : h) {
      bool in = false;
      const auto& v = o.outer;
      for (size_t i = 0, k = v.size() - 1; i < v.size(); k = i++)
        if ((v[i].y() > p.y()) != (v[k].y() > p.y()) &&
            p.x() < (v[k].x() - v[i].x()) * (p.y() - v[i].y()) / (v[k].y() - v[i].y()) + v[i].x())
          in = !in;
      if (!in) throw Error(name + " is not inside the outline");
    }
    for (size_t i = 0; i < j; ++i)
      for (size_t a = 0; a < h.size(); ++a)
        for (size_t b = 0; b < o.holes[i].size(); ++b)
          if (segments_intersect(h[a], h[(a + 1) % h.size()], o.holes[i][b], o.holes[i][(b + 1) % o.holes[i].size()]))
            throw Error(name + " overlaps hole " + std::to_string(i));
  }
}

double outline_area(const Outline& o) {
  double a = signed_area(o.outer);
  for (const auto& h : o.holes) a -= std::abs(signed_area(h));
  return a;
}

}  // namespace ice
