// Reading and writing the run file (run.h5), layout in docs/file-formats.md.
// RunWriter is used by icesim; RunReader by icefl, icerender and tests.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ice/geometry.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/util/h5.hpp"

namespace ice {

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
};

class RunReader {
 public:
  // Throws ice::Error with one line naming the file and what is wrong
  // (not HDF5, not an icesim run file, missing group, truncated).
  explicit RunReader(const std::string& path);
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

  // Frames.
  int frame_count() const;
  std::vector<double> frame_times() const;
  RunFrame frame(int k) const;

  // Loads and the energy ledger (same samples).
  LoadRecord loads() const;
  std::map<std::string, std::vector<double>> energy() const;

 private:
  std::string path_;
  std::unique_ptr<h5::File> file_;
};

}  // namespace ice
