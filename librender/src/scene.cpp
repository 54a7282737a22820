#include "icerender/scene.hpp"

#include <nlohmann/json.hpp>

namespace ice::render {

LoadCurve load_curve(const LoadRecord& loads) {
  LoadCurve c;
  for (size_t i = 0; i < loads.time.size(); ++i) {
    if (i >= loads.force.size() || loads.force[i].empty()) break;
    c.pushed_length.push_back(loads.pushed_length[i]);
    c.force.push_back(-loads.force[i][0].x());
  }
  return c;
}

std::vector<double> MemoryFrames::frame_times() const {
  std::vector<double> t;
  for (const auto& f : frames) t.push_back(f.time);
  return t;
}

RunFrame MemoryFrames::frame(int k) const {
  if (k < 0 || k >= frame_count()) throw Error("frame " + std::to_string(k) + " out of range");
  return frames[k];
}

SceneModel scene_from_run(const RunReader& reader) {
  SceneModel s;
  s.shapes = reader.shapes();
  s.roles = reader.roles();
  s.beams = reader.beams();
  if (s.roles.size() != s.shapes.size())
    throw Error(reader.path() + ": /model/role has " + std::to_string(s.roles.size()) + " entries for " +
                std::to_string(s.shapes.size()) + " bodies");
  // The water surface from the resolved case; an unreadable case keeps the defaults.
  auto j = nlohmann::json::parse(reader.case_json(), nullptr, false);
  if (j.is_object() && j.contains("water") && j["water"].is_object()) {
    const auto& w = j["water"];
    if (w.contains("enabled") && w["enabled"].is_boolean()) s.water = w["enabled"].get<bool>();
    if (w.contains("surface_z") && w["surface_z"].is_number()) s.water_z = w["surface_z"].get<double>();
  }
  return s;
}

void check_frame(const SceneModel& scene, const RunFrame& f) {
  const size_t n = scene.shapes.size();
  auto bad = [&](const char* what, size_t have, size_t want) {
    throw Error(std::string("frame at t = ") + std::to_string(f.time) + " has " + std::to_string(have) + " " + what +
                " for " + std::to_string(want));
  };
  if (f.position.size() != n) bad("positions", f.position.size(), n);
  if (f.orientation.size() != n) bad("orientations", f.orientation.size(), n);
  if (!f.velocity.empty() && f.velocity.size() != n) bad("velocities", f.velocity.size(), n);
  if (!f.beam_damage.empty() && f.beam_damage.size() != scene.beams.size())
    bad("beam damage values", f.beam_damage.size(), scene.beams.size());
}

RunFrame rest_frame(const SceneModel& scene, const std::vector<Vec3>& positions, double time) {
  RunFrame f;
  f.time = time;
  f.position = positions;
  f.orientation.assign(positions.size(), Quat::Identity());
  f.velocity.assign(positions.size(), Vec3::Zero());
  f.beam_damage.assign(scene.beams.size(), 0.0f);
  return f;
}

ConvexPolyhedron centred_prism(const std::vector<Vec2>& plan, double z0, double z1, Vec3* centroid) {
  const int k = static_cast<int>(plan.size());
  if (k < 3 || !(z1 > z0)) throw Error("prism needs 3+ plan vertices and z1 > z0");
  // Area centroid of the plan polygon.
  double a = 0, cx = 0, cy = 0;
  for (int i = 0; i < k; ++i) {
    const Vec2& p = plan[i];
    const Vec2& q = plan[(i + 1) % k];
    double c = p.x() * q.y() - q.x() * p.y();
    a += c;
    cx += (p.x() + q.x()) * c;
    cy += (p.y() + q.y()) * c;
  }
  if (!(a > 0)) throw Error("prism plan is not counter-clockwise");
  Vec3 c(cx / (3 * a), cy / (3 * a), 0.5 * (z0 + z1));
  if (centroid) *centroid = c;
  ConvexPolyhedron p;
  for (int i = 0; i < k; ++i) p.vertices.push_back(Vec3(plan[i].x(), plan[i].y(), z0) - c);
  for (int i = 0; i < k; ++i) p.vertices.push_back(Vec3(plan[i].x(), plan[i].y(), z1) - c);
  std::vector<int> bottom, top;
  for (int i = k - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < k; ++i) top.push_back(k + i);
  p.faces.push_back(bottom);
  p.faces.push_back(top);
  p.planes.push_back({-Vec3::UnitZ(), -(z0 - c.z())});
  p.planes.push_back({Vec3::UnitZ(), z1 - c.z()});
  for (int i = 0; i < k; ++i) {
    int j = (i + 1) % k;
    p.faces.push_back({i, j, k + j, k + i});
    Vec2 e = plan[j] - plan[i];
    Vec3 n = Vec3(e.y(), -e.x(), 0).normalized();
    p.planes.push_back({n, n.dot(p.vertices[i])});
  }
  return p;
}

}  // namespace ice::render
