// The icesim driver (see ice/run_case.hpp), in four parts:
//   resolve_run   the case (from the file or the checkpoint), mesh, model, time step
//   open_outputs  the run file (new, or continued on resume), checkpoint path, first state
//   run_loop      steps with samples, frames, flushes, checkpoints, progress, signals
//   finish_run    the last checkpoint, the run file's status and name, the summary
#include "ice/run_case.hpp"

#include <omp.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>

#include "ice/checkpoint.hpp"
#include "ice/run_file.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "run/progress.hpp"
#include "ice/util/format.hpp"

namespace ice {

namespace fs = std::filesystem;

namespace {

std::atomic<int> stop_signal{0};
extern "C" void on_stop_signal(int sig) { stop_signal.store(sig); }

// Installs SIGINT/SIGTERM/SIGUSR1 handlers for the lifetime of the run loop;
// the loop finishes its step, flushes, marks the run interrupted and writes a
// checkpoint. SIGUSR1 is the warning a batch scheduler sends before a time
// limit (Slurm's --signal=USR1@<seconds>), which would otherwise kill icesim.
struct SignalGuard {
  static constexpr int signals[] = {SIGINT, SIGTERM, SIGUSR1};
  struct sigaction old[3] {};
  SignalGuard() {
    stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    for (int k = 0; k < 3; ++k) sigaction(signals[k], &sa, &old[k]);
  }
  ~SignalGuard() {
    for (int k = 0; k < 3; ++k) sigaction(signals[k], &old[k], nullptr);
  }
};

std::string default_checkpoint(const std::string& output) {
  fs::path p(output);
  const std::string stem = p.extension() == ".h5" ? p.stem().string() : p.filename().string();
  return (p.parent_path() / (stem + ".ckpt.h5")).string();
}

void check_output_folder(const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir)) throw Error("output folder '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw Error("output folder '" + dir.string() + "' is not writable");
  if (fs::is_directory(path)) throw Error("output '" + path + "' is a folder");
}

std::int64_t steps_for(double interval, double dt) {
  return std::max<std::int64_t>(1, std::llround(interval / dt));
}

// A run file named in a checkpoint, found from where the checkpoint is now:
// the name is relative to the checkpoint's folder (older checkpoints hold an
// absolute path: its file name beside the checkpoint).
std::string beside_checkpoint(const std::string& checkpoint, const std::string& stored) {
  const fs::path folder = fs::absolute(checkpoint).parent_path();
  const fs::path p(stored);
  return (folder / (p.is_absolute() ? p.filename() : p)).lexically_normal().string();
}

// The run file beside a checkpoint must be the one that wrote it: the same
// case, at least the checkpoint's frames and samples, and the last of them
// within one interval before the checkpoint's time (not a later segment or
// another run of the same case that stopped elsewhere).
void require_run_file_matches(const std::string& run, const std::string& checkpoint, const CheckpointInfo& ckpt,
                              const Case& c, const State& s, double dt) {
  const RunReader r(run);
  const std::string what = "run file '" + run + "' does not belong to checkpoint '" + checkpoint + "': ";
  if (r.case_json() != ckpt.case_json) throw Error(what + "its case differs");
  if (r.frame_count() < ckpt.run_frames || r.sample_count() < ckpt.run_samples)
    throw Error(what + "it has " + std::to_string(r.frame_count()) + " frames and " + std::to_string(r.sample_count()) +
                " load samples, the checkpoint needs " + std::to_string(ckpt.run_frames) + " and " +
                std::to_string(ckpt.run_samples));
  const auto near_checkpoint = [&](double t, double interval) {
    const double slack = 1e-9 * std::max(1.0, s.time);
    return t <= s.time + slack && t > s.time - interval - slack;
  };
  const double frame_step = steps_for(c.output.frame_interval, dt) * dt;
  const double sample_step = steps_for(c.output.load_interval, dt) * dt;
  if (ckpt.run_frames > 0 && !near_checkpoint(r.frame_times()[static_cast<size_t>(ckpt.run_frames - 1)], frame_step))
    throw Error(what + "its frame " + std::to_string(ckpt.run_frames) + " is not the last before t = " + fmt(s.time) + " s");
  if (ckpt.run_samples > 0 && !near_checkpoint(r.loads().time[static_cast<size_t>(ckpt.run_samples - 1)], sample_step))
    throw Error(what + "its load sample " + std::to_string(ckpt.run_samples) + " is not the last before t = " +
                fmt(s.time) + " s");
}

// What the run is: its case, mesh and model with the time step set.
struct ResolvedRun {
  CheckpointInfo ckpt;  // when resuming
  Case c;
  SheetMesh mesh;
  Model m;
};

// The case from the file (with overrides) or the checkpoint's, then the
// mesh, the model (result.scene) and the time step (result.time_step). With
// --check a refused time step still prints the report before it throws.
ResolvedRun resolve_run(const RunOptions& opt, std::ostream& out, RunResult& result) {
  ResolvedRun r;
  CheckpointInfo& ckpt = r.ckpt;
  Case& c = r.c;
  std::vector<std::string> sets = opt.sets;
  if (!opt.mesh.empty()) sets.push_back("mesh.file=" + nlohmann::json(fs::absolute(opt.mesh).string()).dump());
  if (!opt.resume.empty()) {
    ckpt = read_checkpoint_info(opt.resume);
    c = parse_case(ckpt.case_json, {}, ".", opt.resume + " (case)");
    if (!opt.case_path.empty()) {
      const Case given = load_case(opt.case_path, sets);
      if (given.resolved_json != c.resolved_json)
        throw Error("the case '" + opt.case_path + "' (with its --set/--mesh) differs from the one checkpoint '" +
                    opt.resume + "' was written with; omit CASE to resume with the checkpoint's case");
    } else if (!sets.empty()) {
      throw Error("--set and --mesh cannot change a resumed run (the checkpoint holds its case)");
    }
  } else {
    if (opt.case_path.empty()) throw Error("no case file given");
    c = load_case(opt.case_path, sets);
  }

  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (opt.threads < 0) throw Error("--threads must be >= 0");

  r.mesh = case_mesh(c);
  r.m = build_model(c, r.mesh, &result.scene);
  Model& m = r.m;
  if (!opt.resume.empty()) {
    result.time_step.limit = stable_time_step(m);
    result.time_step.dt = ckpt.dt;
    m.dt = ckpt.dt;
  } else if (opt.check) {
    try {
      result.time_step = choose_time_step(c, m, opt.force);
    } catch (const Error& e) {
      TimeStepChoice t;
      t.limit = stable_time_step(m);
      t.dt = c.dt;
      out << check_report(c, result.scene, t, m);
      throw;
    }
  } else {
    result.time_step = choose_time_step(c, m, opt.force);
  }
  return r;
}

// Where the run writes, and the writer.
struct RunOutputs {
  std::string output;           // the run file's final name
  std::string partial;          // <output>.partial, written until the run completes
  std::string checkpoint_path;
  std::unique_ptr<RunWriter> writer;
};

// The output paths (checked before anything is written), the first state
// and the run file: a new one with the initial frame and sample, or on
// resume the checkpoint's state and its run file continued. The run file is
// written as <output>.partial and renamed when the run completes, so a good
// result is never replaced by a partial one.
RunOutputs open_outputs(const RunOptions& opt, const ResolvedRun& r, std::int64_t end_step, double t_end, State& s,
                        std::ostream& log) {
  const CheckpointInfo& ckpt = r.ckpt;
  const Case& c = r.c;
  const Model& m = r.m;
  RunOutputs o;
  o.output = opt.resume.empty() || !opt.output.empty() ? opt.output : beside_checkpoint(opt.resume, ckpt.output_path);
  if (o.output.empty()) throw Error("no output file given (-o)");
  check_output_folder(o.output);
  o.partial = o.output + ".partial";
  o.checkpoint_path = opt.checkpoint.empty() ? default_checkpoint(o.output) : opt.checkpoint;
  check_output_folder(o.checkpoint_path);

  RunWriterOptions wopt;
  wopt.vertex_positions = c.output.vertex_positions;
  if (!opt.resume.empty()) {
    s = read_checkpoint(opt.resume, m);
    if (s.step >= end_step)
      throw Error("checkpoint '" + opt.resume + "' is at t = " + fmt(s.time) + " s, not before the end time " + fmt(t_end) +
                  " s; give a later --until");
    // Continue the run file beside the checkpoint: the partial one of an
    // interrupted run, or a copy of the finished one (kept intact until this
    // run completes). Without one, a new run file starts at the checkpoint.
    const std::string source = beside_checkpoint(opt.resume, ckpt.run_path);
    const std::string finished = beside_checkpoint(opt.resume, ckpt.output_path);
    const std::string found = fs::exists(source) ? source : fs::exists(finished) ? finished : "";
    if (found.empty()) {
      o.writer = std::make_unique<RunWriter>(o.partial, m, c.resolved_json, wopt);
      o.writer->write_frame(m, s);
      o.writer->flush();
      log << "icesim: no run file beside checkpoint '" << opt.resume << "' ('" << source
          << "'): starting a new run file '" << o.partial << "' at t = " << fmt(s.time)
          << " s; the loads before it are in the run file that wrote the checkpoint\n";
    } else {
      require_run_file_matches(found, opt.resume, ckpt, c, s, m.dt);
      if (fs::absolute(found) != fs::absolute(o.partial))
        fs::copy_file(found, o.partial, fs::copy_options::overwrite_existing);
      o.writer = RunWriter::reopen(o.partial, m, ckpt.run_frames, ckpt.run_samples, wopt);
    }
    log << "icesim: resuming at t = " << fmt(s.time) << " s (step " << s.step << ") from '" << opt.resume << "'\n";
  } else {
    s = initial_state(m);
    s.external_force = external_forces(c, r.mesh, m);
    o.writer = std::make_unique<RunWriter>(o.partial, m, c.resolved_json, wopt);
    o.writer->write_frame(m, s);
    o.writer->write_sample(m, s);
    o.writer->flush();
  }
  return o;
}

void save_checkpoint(RunOutputs& o, const Case& c, double dt, const State& s, RunResult& result) {
  o.writer->flush();
  CheckpointInfo info;
  info.case_json = c.resolved_json;
  // Relative to the checkpoint's folder, so that the run folder can move.
  const fs::path folder = fs::absolute(o.checkpoint_path).parent_path();
  info.run_path = fs::relative(fs::absolute(o.partial), folder).string();
  info.output_path = fs::relative(fs::absolute(o.output), folder).string();
  info.run_frames = o.writer->frames();
  info.run_samples = o.writer->samples();
  info.dt = dt;
  write_checkpoint(o.checkpoint_path, s, info);
  result.checkpoint_path = o.checkpoint_path;
}

// Steps to end_step, writing samples and frames at their intervals,
// flushing and checkpointing by wall time, until done or stopped by a
// signal (or opt.interrupt_after_steps). Returns whether it was
// interrupted. A NumericalError marks the run file failed, keeps it with
// the bad state as its last frame, and is thrown on with where it happened.
bool run_loop(const RunOptions& opt, const ResolvedRun& r, std::int64_t end_step, double t_end, State& s,
              Workspace& w, RunOutputs& o, RunResult& result, std::ostream& log) {
  const Case& c = r.c;
  const Model& m = r.m;
  const double dt = m.dt;
  const std::int64_t frame_every = steps_for(c.output.frame_interval, dt);
  const std::int64_t sample_every = steps_for(c.output.load_interval, dt);
  w.resize(m);
  w.profile = true;
  const bool tty = isatty(STDERR_FILENO) != 0;
  Progress progress(log, opt.progress, tty, s.time, t_end);
  using clock = std::chrono::steady_clock;
  auto last_flush = clock::now(), last_checkpoint = clock::now();
  bool interrupted = false;
  const std::int64_t first_step = s.step;
  bool warned_chatter = false;
  try {
    while (s.step < end_step) {
      step(m, s, w);
      ++result.steps;
      if (w.contact.chattering_pairs > 0 && !warned_chatter) {
        // Once per run: the count so far is in the summary.
        log << "icesim: warning: t = " << fmt(s.time) << " s: " << w.contact.chattering_pairs
            << " contact pairs chatter (normal speed flipping sign at every step): dt = " << fmt(dt)
            << " s is beyond the stable limit of their contact stack (docs/theory.md, \"Time step\")\n";
        warned_chatter = true;
      }
      if (s.step % sample_every == 0) o.writer->write_sample(m, s);
      if (s.step % frame_every == 0) o.writer->write_frame(m, s);
      progress.update(s.time, s.pushed_length, s.broken_beams, s.step - first_step);
      const auto now = clock::now();
      if (std::chrono::duration<double>(now - last_flush).count() >= c.output.flush_interval) {
        o.writer->flush();
        last_flush = now;
      }
      if (c.output.checkpoint_interval > 0 &&
          std::chrono::duration<double>(now - last_checkpoint).count() >= c.output.checkpoint_interval) {
        save_checkpoint(o, c, dt, s, result);
        last_checkpoint = clock::now();
      }
      if (stop_signal.load() != 0 || (opt.interrupt_after_steps >= 0 && result.steps >= opt.interrupt_after_steps)) {
        interrupted = true;
        break;
      }
    }
  } catch (const NumericalError& e) {
    // Keep what was written, with the bad state as the last frame for diagnosis.
    try {
      o.writer->write_frame(m, s);
      o.writer->set_status("failed");
      o.writer->close();
    } catch (...) {
    }
    throw NumericalError(std::string(e.what()) + " at t = " + fmt(s.time) + " s (step " + std::to_string(s.step) +
                         "); the run so far is in '" + o.partial + "'");
  } catch (const Error& e) {
    // A write failed (a full disk): mark the run failed if the file still
    // takes it; what was flushed before stays readable. The last checkpoint
    // written (atomically: never half a checkpoint) continues the run.
    try {
      o.writer->set_status("failed");
      o.writer->close();
    } catch (...) {
    }
    std::string hint = "; what was flushed before is readable in '" + o.partial + "'";
    if (!result.checkpoint_path.empty())
      hint += "; once there is room, continue from the last checkpoint: icesim --resume " + result.checkpoint_path;
    throw Error(std::string(e.what()) + " at t = " + fmt(s.time) + " s" + hint);
  }
  progress.finish(s.time, s.pushed_length, s.broken_beams, s.step - first_step);
  return interrupted;
}

// The last checkpoint and the run file's status; a complete run's file gets
// its final name and its ParaView sidecar, and the summary with the share
// of each stage in the wall time.
void finish_run(const RunOptions& opt, const ResolvedRun& r, bool interrupted, const State& s, const Workspace& w,
                RunOutputs& o, RunResult& result, std::ostream& out, std::ostream& log) {
  save_checkpoint(o, r.c, r.m.dt, s, result);
  o.writer->set_status(interrupted ? "interrupted" : "complete");
  o.writer->close();
  o.writer.reset();
  if (interrupted) {
    result.status = "interrupted";
    result.run_path = o.partial;
    log << "icesim: interrupted at t = " << fmt(s.time) << " s; run so far in '" << o.partial
        << "', continue with: icesim --resume " << o.checkpoint_path;
    if (opt.until > 0) log << " --until " << fmt(opt.until, 15);
    log << "\n";
    return;
  }
  fs::rename(o.partial, o.output);
  write_run_xdmf(o.output);
  result.status = "complete";
  result.run_path = o.output;
  double total = 0;
  for (double t : w.stage_seconds) total += t;
  out << "icesim: done: t = " << fmt(s.time) << " s, " << result.steps << " steps, " << s.broken_beams
      << " broken beams, " << escaped_bodies(r.m, s) << " bodies out of the tank";
  if (w.contact.most_chattering_pairs > 0)
    out << ", up to " << w.contact.most_chattering_pairs << " contact pairs chattering in a step";
  out << "\n"
      << "icesim: wrote '" << o.output << "', '" << fs::path(o.output).replace_extension(".xdmf").string()
      << "' (ParaView) and checkpoint '" << o.checkpoint_path << "'\n";
  if (total > 0) {
    out << "icesim: stage time:";
    for (int k = 0; k < stage_count; ++k)
      if (w.stage_seconds[static_cast<size_t>(k)] > 0)
        out << " " << stage_name(k) << " " << fmt(100 * w.stage_seconds[static_cast<size_t>(k)] / total, 3) << "%";
    out << "\n";
  }
}

}  // namespace

RunResult run_case(const RunOptions& opt) {
  std::ostream& out = opt.out ? *opt.out : std::cout;
  std::ostream& log = opt.log ? *opt.log : std::cerr;
  RunResult result;
  const ResolvedRun r = resolve_run(opt, out, result);
  if (opt.check) {
    out << check_report(r.c, result.scene, result.time_step, r.m);
    result.status = "checked";
    return result;
  }
  const double t_end = opt.until > 0 ? opt.until : r.c.duration;
  const std::int64_t end_step = std::llround(t_end / r.m.dt);
  if (opt.resume.empty())
    for (const std::string& w : scene_warnings(r.c, r.m)) log << "icesim: warning: " << w << "\n";
  State s;
  RunOutputs o = open_outputs(opt, r, end_step, t_end, s, log);
  Workspace w;
  const SignalGuard signals;  // until the run is finished and checkpointed
  const bool interrupted = run_loop(opt, r, end_step, t_end, s, w, o, result, log);
  finish_run(opt, r, interrupted, s, w, o, result, out, log);
  result.state = std::move(s);
  return result;
}

}  // namespace ice
