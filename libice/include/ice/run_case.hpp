// The icesim driver as a library call: case -> mesh -> model -> time step ->
// run loop with output, checkpoints, progress and signal handling. The app
// only parses arguments into RunOptions; tests call run_case directly.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "ice/case.hpp"
#include "ice/scene.hpp"
#include "ice/state.hpp"

namespace ice {

struct RunOptions {
  std::string case_path;           // the case file; empty with resume: the checkpoint's case
  std::vector<std::string> sets;   // --set key.path=value overrides
  std::string mesh;                // --mesh: overrides mesh.file
  std::string output = "run.h5";   // the run file; written as <output>.partial and renamed when done
  std::string checkpoint;          // checkpoint file; empty: <output stem>.ckpt.h5
  std::string resume;              // continue from this checkpoint
  int threads = 0;                 // OpenMP threads; 0: OpenMP's default
  double until = 0.0;              // stop at this simulated time [s]; 0: time.duration
  bool check = false;              // print the resolved case, counts and dt, then stop
  bool force = false;              // accept a time.dt above the stable limit
  bool progress = true;            // progress on stderr (a bar on a TTY, plain lines otherwise)
  std::ostream* out = nullptr;     // --check report and the summary (default std::cout)
  std::ostream* log = nullptr;     // progress and messages (default std::cerr)
  // Stop as if interrupted (SIGINT) after this many steps of this
  // invocation; < 0: never. For tests of the interrupt path.
  std::int64_t interrupt_after_steps = -1;
};

struct RunResult {
  std::string status;           // complete, interrupted, checked
  std::string run_path;         // where the run file is (final name, or the .partial when interrupted)
  std::string checkpoint_path;  // the last checkpoint written ("" if none)
  std::int64_t steps = 0;       // steps taken by this invocation
  TimeStepChoice time_step;
  SceneSummary scene;
  State state;                  // the final state
};

// Throws ice::Error (one line) on bad input; NumericalError when the run
// goes bad (the run file is then marked failed and kept as .partial).
RunResult run_case(const RunOptions& options);

// The --check report: the resolved case, the counts, the time step as a
// fraction of its stable limit.
std::string check_report(const Case& c, const SceneSummary& scene, const TimeStepChoice& t, const Model& m);

}  // namespace ice
