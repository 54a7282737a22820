// Reading and writing the run file (run.h5), layout in docs/file-formats.md.
// RunWriter is used by icesim; RunReader by icefl, icerender and tests.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ice/geometry.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice {

namespace h5 {
class File;  // ice/util/h5.hpp: kept out of this header so users do not see <hdf5.h>
}

inline constexpr const char* run_format = "ice-fdem-run";
inline constexpr int run_schema_version = 1;

struct RunFrame {
  double time = 0.0, pushed_length = 0.0;
  std::vector<Vec3> position;
  std::vector<Quat> orientation;
  std::vector<Vec3> velocity;
  std::vector<float> beam_damage;
};

struct LoadRecord {
  std::vector<double> time, pushed_length;
  std::vector<std::vector<Vec3>> force;   // [sample][structure]
  std::vector<std::vector<Vec3>> moment;  // [sample][structure]
  std::vector<std::int64_t> broken_beams;
  std::vector<std::int64_t> escaped_bodies;  // dynamic bodies out of the tank (escaped_bodies); empty in older files
};

// The energy ledger as (name, value) pairs in a fixed order; the names are
// the /energy/<term> datasets.
std::vector<std::pair<std::string, double>> energy_terms(const EnergyLedger& e);

class RunReader {
 public:
  // Throws ice::Error with one line naming the file and what is wrong
  // (not HDF5, not an icesim run file, missing group, truncated).
  explicit RunReader(const std::string& path);
  ~RunReader();
  RunReader(RunReader&&) noexcept;
  RunReader& operator=(RunReader&&) noexcept;
  const std::string& path() const { return path_; }
  std::string case_json() const;
  std::string status() const;  // running, complete, interrupted, failed

  // Model.
  int body_count() const;
  std::vector<ConvexPolyhedron> shapes() const;  // body frame
  std::vector<BodyKind> kinds() const;
  std::vector<BodyRole> roles() const;
  std::vector<std::int32_t> structure_of() const;
  std::vector<double> masses() const;
  std::vector<Vec3> initial_positions() const;
  std::vector<std::array<int, 2>> beams() const;
  std::vector<std::string> structure_names() const;
  std::vector<double> structure_widths() const;

  // Frames. Only complete frames are counted (a run killed between two
  // flushes may have longer datasets for some fields).
  int frame_count() const;
  std::vector<double> frame_times() const;
  RunFrame frame(int k) const;

  // Loads and the energy ledger (same samples; complete samples only).
  LoadRecord loads() const;
  int sample_count() const { return samples_; }
  std::map<std::string, std::vector<double>> energy() const;

 private:
  std::string path_;
  std::unique_ptr<h5::File> file_;
  int frames_ = 0, samples_ = 0, bodies_ = 0, beams_ = 0, structures_ = 0;
};

struct RunWriterOptions {
  // Also write /frames/vertex_position (world vertices) and per-triangle
  // body fields (float32) so the .xdmf sidecar shows bodies as triangle
  // meshes in ParaView.
  bool vertex_positions = true;
};

// Writes a run file as the run goes: /case, /model at creation, then frames
// and load/energy samples appended (chunked, compressed). flush() makes
// everything written so far durable and readable; status "running" until
// set_status(). Not thread-safe; call from the run loop.
class RunWriter {
 public:
  // Creates (truncates) `path`.
  RunWriter(const std::string& path, const Model& m, const std::string& case_json, RunWriterOptions options = {});
  // Reopens an existing run file written for the same model (resume) and
  // cuts its frames to `frames` and its samples to `samples` rows.
  static std::unique_ptr<RunWriter> reopen(const std::string& path, const Model& m, std::int64_t frames,
                                           std::int64_t samples, RunWriterOptions options = {});
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  void write_frame(const Model& m, const State& s);
  void write_sample(const Model& m, const State& s);  // /loads and /energy
  void flush();
  void set_status(const std::string& status);  // running, complete, interrupted, failed
  void close();  // flush and close; further calls are errors

  std::int64_t frames() const { return frames_; }
  std::int64_t samples() const { return samples_; }
  const std::string& path() const { return path_; }

 private:
  RunWriter() = default;
  void open_appenders(bool create);

  std::string path_;
  RunWriterOptions options_;
  std::unique_ptr<h5::File> file_;
  int bodies_ = 0, beams_ = 0, structures_ = 0, vertices_ = 0, triangles_ = 0;
  std::int64_t frames_ = 0, samples_ = 0;
  std::vector<std::string> energy_names_;
  struct Appenders;
  std::unique_ptr<Appenders> app_;
};

// The triangles of every body's faces (fan triangulation), with global
// vertex indices into the concatenated body vertices (/model/vertices).
struct BodyTriangles {
  std::vector<std::array<std::int32_t, 3>> triangles;
  std::vector<std::int32_t> triangle_body;
  std::vector<std::int32_t> vertex_start;  // [n+1]
};
BodyTriangles body_triangles(const std::vector<ConvexPolyhedron>& shapes);

// Writes the ParaView sidecar for a run file: `xdmf_path` (default: the run
// path with .h5 replaced by .xdmf) refers to the run file by its file name,
// so keep both in one folder. Frames: bodies as triangle meshes (fields
// body, role, kind, speed, damage), beams as 2-node polylines (damage),
// centroids as points (velocity).
void write_run_xdmf(const std::string& run_path, std::string xdmf_path = "");

}  // namespace ice
