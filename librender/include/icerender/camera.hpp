// Cameras: perspective, eye / target / up, vertical field of view. Presets
// (side, iso, top) are fitted so that a box (the scene over the whole
// sequence) is inside the image with a margin; "edge" follows the ice edge at
// the structure; "interaction" frames the structure and the ice at it (the
// rubble), following it smoothly through a sequence.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "icerender/scene.hpp"

namespace ice::render {

struct Box {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  bool empty() const { return lo.x() > hi.x(); }
  void add(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void add(const Box& b) { if (!b.empty()) { add(b.lo); add(b.hi); } }
  Vec3 centre() const { return 0.5 * (lo + hi); }
};

struct Camera {
  Vec3 eye = Vec3(0, -10, 5), target = Vec3::Zero(), up = Vec3::UnitZ();
  double fov_deg = 30.0;  // vertical
};

// World-space box of every vertex of the bodies (roles filter: all if empty).
Box scene_box(const SceneModel& scene, const RunFrame& frame, const std::vector<BodyRole>& roles = {});

enum class CameraPreset { side, iso, top, edge, interaction };
// "side", "iso", "top", "edge", "interaction"; ice::Error listing them otherwise.
CameraPreset parse_preset(const std::string& name);
std::string preset_name(CameraPreset p);

// A camera looking along `direction` with `up`, placed so that every corner
// of `box` projects inside the image with `margin` (fraction of the half
// width/height) left free.
Camera fit_camera(const Box& box, const Vec3& direction, const Vec3& up, double aspect, double fov_deg = 30.0,
                  double margin = 0.06);

// side: from -y, 8 degrees above the horizon; iso: from (+x, -y, +z) quarter
// (azimuth 35 degrees from the side, 30 degrees down); top: from +z (x right,
// y up). All fitted to `box`.
Camera preset_camera(CameraPreset preset, const Box& box, double aspect);

// The region at the structure: the structure's box, extended in +x to the
// ice edge (the smallest x of the main fragment's vertices) plus `ahead` m,
// and everything ice within it; seen like iso but from closer in.
Box edge_box(const SceneModel& scene, const RunFrame& frame, double ahead = 1.5);
Camera edge_camera(const SceneModel& scene, const RunFrame& frame, double aspect);
Camera edge_camera(const Box& edge, double aspect);  // fitted to an edge_box

// The interaction zone at one frame: the structure's box and every vertex of
// the ice bodies (not the static ice cover) that are at the structure or
// are rubble: a centroid within `reach` m of the structure's box in plan,
// or a body out of the sheet's plane (its centroid more than half its
// thickness above or below the intact sheet's median centroid level, or its
// normal tilted more than 15 degrees). Without a structure: the whole scene.
Box interaction_box(const SceneModel& scene, const RunFrame& frame, double reach = 2.0);

// Boxes that follow `boxes` (one per frame at `times` [s], any order)
// without jumps: each face of box k is the farthest that face of any box j
// reaches after moving back by `speed` * |t_k - t_j|, so every result holds
// its own box and no face moves faster than `speed` [m/s of simulated time].
std::vector<Box> follow_boxes(const std::vector<Box>& boxes, const std::vector<double>& times, double speed);

// The interaction camera: from the sheet's side, 30 degrees round towards
// the sheet and 20 degrees down, fitted to `zone` with an 8 % margin.
Camera interaction_camera(const Box& zone, double aspect);

// Near/far planes that hold `box` (and the eye never inside the near plane).
void clip_planes(const Camera& c, const Box& box, double* near_plane, double* far_plane);
Eigen::Matrix4d view_matrix(const Camera& c);
Eigen::Matrix4d projection_matrix(const Camera& c, double aspect, double near_plane, double far_plane);

// Pixel coordinates (x right, y down, origin at the top-left corner) of a
// world point; false if behind the eye.
bool project(const Camera& c, int width, int height, const Vec3& p, Vec2* pixel);

}  // namespace ice::render
