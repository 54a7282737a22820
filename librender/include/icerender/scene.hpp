// What icerender draws: the bodies' body-frame shapes and roles (fixed over a
// run), and frames of poses, velocities and beam damage (ice::RunFrame).
// A FrameSource hands out frames: from a run file (RunFrames) or from memory
// (MemoryFrames, used by tests and benchmarks).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ice/geometry.hpp"
#include "ice/model.hpp"
#include "ice/run_file.hpp"

namespace ice::render {

struct SceneModel {
  std::vector<ConvexPolyhedron> shapes;  // body frame, centroid at origin
  std::vector<BodyRole> roles;
  std::vector<std::array<int, 2>> beams;  // bodies joined by each beam
  bool water = true;
  double water_z = 0.0;  // still water surface [m]
  int body_count() const { return static_cast<int>(shapes.size()); }
};

// The horizontal load F on the first structure against the pushed length L,
// for the inset. F = -force_x, the sign convention of ice/analysis.hpp (the
// sheet is pushed in -x onto the structure, so F > 0 while it loads it).
struct LoadCurve {
  std::vector<double> pushed_length;  // L [m]
  std::vector<double> force;          // F [N]
  bool empty() const { return pushed_length.empty(); }
};
LoadCurve load_curve(const LoadRecord& loads);

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual int frame_count() const = 0;
  virtual std::vector<double> frame_times() const = 0;
  virtual RunFrame frame(int k) const = 0;
  virtual LoadCurve loads() const { return {}; }
};

class MemoryFrames : public FrameSource {
 public:
  std::vector<RunFrame> frames;
  LoadCurve curve;
  int frame_count() const override { return static_cast<int>(frames.size()); }
  std::vector<double> frame_times() const override;
  RunFrame frame(int k) const override;
  LoadCurve loads() const override { return curve; }
};

// Frames of an icesim run file, read on demand.
class RunFrames : public FrameSource {
 public:
  explicit RunFrames(const RunReader& reader) : reader_(reader) {}
  int frame_count() const override { return reader_.frame_count(); }
  std::vector<double> frame_times() const override { return reader_.frame_times(); }
  RunFrame frame(int k) const override { return reader_.frame(k); }
  LoadCurve loads() const override { return load_curve(reader_.loads()); }

 private:
  const RunReader& reader_;
};

// The scene of a run file: shapes, roles, beams, and the water surface from
// the resolved case (water.enabled, water.surface_z; defaults true, 0).
SceneModel scene_from_run(const RunReader& reader);

// Checks that a frame fits the scene (sizes of every array); throws
// ice::Error naming the first mismatch.
void check_frame(const SceneModel& scene, const RunFrame& frame);

// A frame with every body at rest at `positions`, identity orientation and
// all beams intact.
RunFrame rest_frame(const SceneModel& scene, const std::vector<Vec3>& positions, double time = 0.0);

// A convex prism (plan polygon counter-clockwise, extruded from z0 to z1),
// built directly (no hull), centred on its centroid; `centroid` receives the
// offset. For tests, benchmarks and demo scenes.
ConvexPolyhedron centred_prism(const std::vector<Vec2>& plan, double z0, double z1, Vec3* centroid);

}  // namespace ice::render
