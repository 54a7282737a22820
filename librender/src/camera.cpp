#include "icerender/camera.hpp"

#include <algorithm>
#include <cmath>

#include "icerender/fields.hpp"

namespace ice::render {

namespace {
constexpr double deg = pi / 180.0;

void basis(const Camera& c, Vec3* f, Vec3* r, Vec3* u) {
  *f = (c.target - c.eye).normalized();
  *r = f->cross(c.up).normalized();
  *u = r->cross(*f);
}

std::array<Vec3, 8> corners(const Box& b) {
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k)
    c[k] = Vec3(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z());
  return c;
}

Vec3 view_direction(double azimuth_deg, double elevation_deg) {
  // Eye seen from the target: azimuth from -y towards +x, elevation above the horizon.
  double a = azimuth_deg * deg, e = elevation_deg * deg;
  Vec3 to_eye(std::cos(e) * std::sin(a), -std::cos(e) * std::cos(a), std::sin(e));
  return -to_eye;
}
}  // namespace

Box scene_box(const SceneModel& scene, const RunFrame& frame, const std::vector<BodyRole>& roles) {
  Box b;
  for (int i = 0; i < scene.body_count(); ++i) {
    if (!roles.empty() && std::find(roles.begin(), roles.end(), scene.roles[i]) == roles.end()) continue;
    const Mat3 R = frame.orientation[i].normalized().toRotationMatrix();
    for (const Vec3& v : scene.shapes[i].vertices) b.add(frame.position[i] + R * v);
  }
  return b;
}

CameraPreset parse_preset(const std::string& n) {
  if (n == "side") return CameraPreset::side;
  if (n == "iso") return CameraPreset::iso;
  if (n == "top") return CameraPreset::top;
  if (n == "edge") return CameraPreset::edge;
  if (n == "interaction") return CameraPreset::interaction;
  throw Error("unknown camera '" + n + "' (use iso, side, top, edge or interaction, or eye/target/up in a spec)");
}

std::string preset_name(CameraPreset p) {
  switch (p) {
    case CameraPreset::side: return "side";
    case CameraPreset::iso: return "iso";
    case CameraPreset::top: return "top";
    case CameraPreset::edge: return "edge";
    case CameraPreset::interaction: return "interaction";
  }
  return "?";
}

Camera fit_camera(const Box& box, const Vec3& direction, const Vec3& up, double aspect, double fov_deg,
                  double margin) {
  Camera c;
  c.fov_deg = fov_deg;
  c.up = up;
  const Vec3 f = direction.normalized();
  const Vec3 r = f.cross(up).normalized();
  const Vec3 u = r.cross(f);
  const auto pts = corners(box);
  const double ty = std::tan(0.5 * fov_deg * deg) * (1.0 - margin), tx = ty * aspect;
  // Centre the box's silhouette across the view, then back off until every
  // corner is inside; a second pass re-centres the perspective image.
  Vec3 target = box.centre();
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const Vec3& p : pts) {
    Vec3 d = p - target;
    lo_x = std::min(lo_x, d.dot(r)); hi_x = std::max(hi_x, d.dot(r));
    lo_y = std::min(lo_y, d.dot(u)); hi_y = std::max(hi_y, d.dot(u));
  }
  target += 0.5 * (lo_x + hi_x) * r + 0.5 * (lo_y + hi_y) * u;
  double dist = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    dist = 1e-6;
    for (const Vec3& p : pts) {
      Vec3 d = p - target;
      dist = std::max(dist, std::abs(d.dot(r)) / tx - d.dot(f));
      dist = std::max(dist, std::abs(d.dot(u)) / ty - d.dot(f));
    }
    // Screen extents at this distance, in units of the half width/height.
    double a = 1e300, b = -1e300, cc = 1e300, dd = -1e300;
    for (const Vec3& p : pts) {
      Vec3 d = p - target;
      double depth = dist + d.dot(f);
      double sx = d.dot(r) / (depth * tx), sy = d.dot(u) / (depth * ty);
      a = std::min(a, sx); b = std::max(b, sx); cc = std::min(cc, sy); dd = std::max(dd, sy);
    }
    // Shift the target by the off-centre part, measured at the target's depth.
    target += 0.5 * (a + b) * dist * tx * r + 0.5 * (cc + dd) * dist * ty * u;
  }
  dist = 1e-6;
  for (const Vec3& p : pts) {
    Vec3 d = p - target;
    dist = std::max(dist, std::abs(d.dot(r)) / tx - d.dot(f));
    dist = std::max(dist, std::abs(d.dot(u)) / ty - d.dot(f));
  }
  c.target = target;
  c.eye = target - dist * f;
  return c;
}

Camera preset_camera(CameraPreset preset, const Box& box, double aspect) {
  switch (preset) {
    case CameraPreset::side: return fit_camera(box, view_direction(0.0, 8.0), Vec3::UnitZ(), aspect);
    case CameraPreset::top: return fit_camera(box, -Vec3::UnitZ(), Vec3::UnitY(), aspect);
    case CameraPreset::iso:
    case CameraPreset::edge:
    case CameraPreset::interaction: break;
  }
  return fit_camera(box, view_direction(35.0, 30.0), Vec3::UnitZ(), aspect);
}

Box edge_box(const SceneModel& scene, const RunFrame& frame, double ahead) {
  Box structure = scene_box(scene, frame, {BodyRole::structure});
  auto ids = fragment_ids(scene, frame.beam_damage);
  int main = main_fragment(ids);
  double edge_x = 1e300;
  Box ice;
  for (int i = 0; i < scene.body_count(); ++i) {
    if (ids[i] < 0) continue;
    const Mat3 R = frame.orientation[i].normalized().toRotationMatrix();
    for (const Vec3& v : scene.shapes[i].vertices) {
      Vec3 w = frame.position[i] + R * v;
      ice.add(w);
      if (ids[i] == main) edge_x = std::min(edge_x, w.x());
    }
  }
  if (structure.empty() && ice.empty()) return structure;
  if (edge_x > 1e299) edge_x = ice.empty() ? structure.hi.x() : ice.lo.x();
  double x0 = structure.empty() ? edge_x : structure.lo.x();
  double x1 = std::max(edge_x, structure.empty() ? edge_x : structure.hi.x()) + ahead;
  Box b = structure;
  // Every ice vertex within [x0, x1] (rubble, ride-up, the edge itself).
  for (int i = 0; i < scene.body_count(); ++i) {
    if (ids[i] < 0) continue;
    const Mat3 R = frame.orientation[i].normalized().toRotationMatrix();
    for (const Vec3& v : scene.shapes[i].vertices) {
      Vec3 w = frame.position[i] + R * v;
      if (w.x() >= x0 && w.x() <= x1) b.add(w);
    }
  }
  if (b.empty()) return ice;
  b.hi.x() = std::max(b.hi.x(), x1);
  return b;
}

Camera edge_camera(const SceneModel& scene, const RunFrame& frame, double aspect) {
  Box b = edge_box(scene, frame);
  if (b.empty()) b = scene_box(scene, frame);
  return edge_camera(b, aspect);
}

Camera edge_camera(const Box& edge, double aspect) {
  return fit_camera(edge, view_direction(35.0, 25.0), Vec3::UnitZ(), aspect);
}

Box interaction_box(const SceneModel& scene, const RunFrame& frame, double reach) {
  const Box structure = scene_box(scene, frame, {BodyRole::structure});
  if (structure.empty()) return scene_box(scene, frame);
  // The intact sheet's level: the median centroid z of the main fragment.
  const auto ids = fragment_ids(scene, frame.beam_damage);
  const int main = main_fragment(ids);
  std::vector<double> levels;
  for (int i = 0; i < scene.body_count(); ++i)
    if (ids[i] >= 0 && ids[i] == main) levels.push_back(frame.position[i].z());
  double sheet_z = scene.water_z;
  if (!levels.empty()) {
    std::nth_element(levels.begin(), levels.begin() + levels.size() / 2, levels.end());
    sheet_z = levels[levels.size() / 2];
  }
  const double cos_tilt = std::cos(15.0 * deg);
  Box zone = structure;
  for (int i = 0; i < scene.body_count(); ++i) {
    if (scene.roles[i] != BodyRole::ice) continue;
    const Vec3& c = frame.position[i];
    const double dx = std::max({structure.lo.x() - c.x(), 0.0, c.x() - structure.hi.x()});
    const double dy = std::max({structure.lo.y() - c.y(), 0.0, c.y() - structure.hi.y()});
    const Mat3 R = frame.orientation[i].normalized().toRotationMatrix();
    double z0 = 1e300, z1 = -1e300;  // thickness along the body's own z
    for (const Vec3& v : scene.shapes[i].vertices) z0 = std::min(z0, v.z()), z1 = std::max(z1, v.z());
    const bool near = std::hypot(dx, dy) <= reach;
    const bool out_of_plane = std::abs(c.z() - sheet_z) > 0.5 * (z1 - z0) || std::abs(R(2, 2)) < cos_tilt;
    if (!near && !out_of_plane) continue;
    for (const Vec3& v : scene.shapes[i].vertices) zone.add(c + R * v);
  }
  return zone;
}

std::vector<Box> follow_boxes(const std::vector<Box>& boxes, const std::vector<double>& times, double speed) {
  if (boxes.size() != times.size()) throw Error("follow_boxes: one time per box");
  std::vector<Box> out(boxes.size());
  for (size_t k = 0; k < boxes.size(); ++k)
    for (size_t j = 0; j < boxes.size(); ++j) {
      if (boxes[j].empty()) continue;
      const double slack = speed * std::abs(times[k] - times[j]);
      const Vec3 lo = boxes[j].lo + Vec3::Constant(slack), hi = boxes[j].hi - Vec3::Constant(slack);
      // Only what is left of box j after shrinking by the slack widens box k.
      Box& o = out[k];
      if (o.empty()) { o.lo = lo; o.hi = hi; }
      else { o.lo = o.lo.cwiseMin(lo); o.hi = o.hi.cwiseMax(hi); }
    }
  return out;
}

Camera interaction_camera(const Box& zone, double aspect) {
  return fit_camera(zone, view_direction(30.0, 20.0), Vec3::UnitZ(), aspect, 30.0, 0.08);
}

void clip_planes(const Camera& c, const Box& box, double* near_plane, double* far_plane) {
  Vec3 f, r, u;
  basis(c, &f, &r, &u);
  double lo = 1e300, hi = -1e300;
  for (const Vec3& p : corners(box)) {
    double d = (p - c.eye).dot(f);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  double far = std::max(hi * 1.02, 1e-3);
  *far_plane = far;
  // A floor of far/500 keeps depth resolution for the water plane 3 mm
  // below the ice tops when the eye is inside the box (edge camera).
  *near_plane = std::max(lo * 0.95, far * 2e-3);
}

Eigen::Matrix4d view_matrix(const Camera& c) {
  Vec3 f, r, u;
  basis(c, &f, &r, &u);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& c, double aspect, double n, double f) {
  double t = 1.0 / std::tan(0.5 * c.fov_deg * deg);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

bool project(const Camera& c, int width, int height, const Vec3& p, Vec2* pixel) {
  Eigen::Matrix4d m = projection_matrix(c, static_cast<double>(width) / height, 0.01, 100.0) * view_matrix(c);
  Eigen::Vector4d q = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (q.w() <= 0) return false;
  double x = q.x() / q.w(), y = q.y() / q.w();
  *pixel = Vec2((x + 1) * 0.5 * width, (1 - y) * 0.5 * height);
  return true;
}

}  // namespace ice::render
