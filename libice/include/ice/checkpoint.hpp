// Checkpoints: the full-precision State (bodies, beams, cohesive links,
// contact history, loads, energy ledger) in its own HDF5 file
// (format "ice-fdem-checkpoint", docs/file-formats.md), plus what a resumed
// run needs to continue its run file. A run resumed from a checkpoint
// continues bit for bit.
#pragma once
#include <cstdint>
#include <string>

#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice {

inline constexpr const char* checkpoint_format = "ice-fdem-checkpoint";

struct CheckpointInfo {
  std::string case_json;         // the resolved case the run was started with
  std::string run_path;          // the run file being written (the temporary name)
  std::string output_path;       // the run file's final name
  double dt = 0.0;               // the time step the run uses [s]
  std::int64_t run_frames = 0;   // frames in the run file at the checkpoint
  std::int64_t run_samples = 0;  // load samples in the run file at the checkpoint
};

// Written atomically (temporary + rename): an old checkpoint survives a
// crash while writing the new one.
void write_checkpoint(const std::string& path, const State& s, const CheckpointInfo& info);
CheckpointInfo read_checkpoint_info(const std::string& path);
// Throws ice::Error if the checkpoint does not fit the model (counts differ).
State read_checkpoint(const std::string& path, const Model& m);

}  // namespace ice
