// The icesim driver (see ice/run_case.hpp).
#include "ice/run_case.hpp"

#include <omp.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ice/checkpoint.hpp"
#include "ice/contact.hpp"
#include "ice/run_file.hpp"
#include "ice/step.hpp"
#include "io/progress.hpp"

namespace ice {

namespace fs = std::filesystem;

namespace {

std::atomic<int> stop_signal{0};
extern "C" void on_stop_signal(int sig) { stop_signal.store(sig); }

// Installs SIGINT/SIGTERM handlers for the lifetime of the run loop; the
// loop finishes its step, flushes, marks the run interrupted and writes a
// checkpoint.
struct SignalGuard {
  struct sigaction old_int {}, old_term {};
  SignalGuard() {
    stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

std::string fmt(double v, int precision = 6) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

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

}  // namespace

std::string check_report(const Case& c, const SceneSummary& s, const TimeStepChoice& t, const Model& m) {
  std::ostringstream o;
  o << c.resolved_json << "\n";
  o << "# scene\n"
    << "ice elements      " << s.ice_bodies << " (driven " << s.driven_bodies << "), element size l = "
    << fmt(s.element_size, 4) << " m = " << fmt(s.element_size / c.ice_thickness, 3) << " h\n"
    << "beams             " << s.beams << "\n"
    << "ice cover bodies  " << s.cover_bodies << "\n"
    << "structure bodies  " << s.structure_bodies << " in " << m.structures.size() << " structures\n"
    << "sheet             x " << fmt(s.sheet_x_min, 4) << " .. " << fmt(s.sheet_x_max, 4) << " m, y "
    << fmt(s.sheet_y_min, 4) << " .. " << fmt(s.sheet_y_max, 4) << " m, draft " << fmt(s.draft, 5) << " m\n";
  o << "# time step\n"
    << "stable limit      " << (std::isfinite(t.limit) ? fmt(t.limit, 4) + " s" : std::string("none")) << "\n"
    << "dt                " << fmt(t.dt, 4) << " s" << (t.automatic ? " (auto: safety_factor x limit)" : " (time.dt)")
    << (std::isfinite(t.limit) ? " = " + fmt(t.fraction(), 3) + " of the limit" : std::string()) << "\n"
    << "steps             " << std::llround(c.duration / t.dt) << " for " << fmt(c.duration) << " s\n";
  return o.str();
}

RunResult run_case(const RunOptions& opt) {
  std::ostream& out = opt.out ? *opt.out : std::cout;
  std::ostream& log = opt.log ? *opt.log : std::cerr;
  RunResult result;

  // The case: from the file (with overrides), or the checkpoint's.
  CheckpointInfo ckpt;
  Case c;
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

  const SheetMesh mesh = case_mesh(c);
  Model m = build_model(c, mesh, &result.scene);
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
  if (opt.check) {
    out << check_report(c, result.scene, result.time_step, m);
    result.status = "checked";
    return result;
  }

  const double dt = m.dt;
  const double t_end = opt.until > 0 ? opt.until : c.duration;
  const std::int64_t end_step = std::llround(t_end / dt);
  const std::int64_t frame_every = steps_for(c.output.frame_interval, dt);
  const std::int64_t sample_every = steps_for(c.output.load_interval, dt);

  // Output paths. The run file is written as <output>.partial and renamed
  // when the run completes, so a good result is never replaced by a partial one.
  const std::string output = opt.resume.empty() || !opt.output.empty() ? opt.output : ckpt.output_path;
  if (output.empty()) throw Error("no output file given (-o)");
  check_output_folder(output);
  const std::string partial = output + ".partial";
  const std::string checkpoint_path = opt.checkpoint.empty() ? default_checkpoint(output) : opt.checkpoint;
  check_output_folder(checkpoint_path);

  State s;
  std::unique_ptr<RunWriter> writer;
  RunWriterOptions wopt;
  wopt.vertex_positions = c.output.vertex_positions;
  if (!opt.resume.empty()) {
    s = read_checkpoint(opt.resume, m);
    if (s.step >= end_step)
      throw Error("checkpoint '" + opt.resume + "' is at t = " + fmt(s.time) + " s, not before the end time " + fmt(t_end) +
                  " s; give a later --until");
    // Continue the run file: the partial one of an interrupted run, or a
    // copy of the finished one (kept intact until this run completes).
    std::string source = ckpt.run_path;
    if (!fs::exists(source)) source = ckpt.output_path;
    if (!fs::exists(source))
      throw Error("checkpoint '" + opt.resume + "': its run file '" + ckpt.run_path + "' (or '" + ckpt.output_path +
                  "') is gone");
    if (fs::absolute(source) != fs::absolute(partial)) fs::copy_file(source, partial, fs::copy_options::overwrite_existing);
    writer = RunWriter::reopen(partial, m, ckpt.run_frames, ckpt.run_samples, wopt);
    log << "icesim: resuming at t = " << fmt(s.time) << " s (step " << s.step << ") from '" << opt.resume << "'\n";
  } else {
    s = initial_state(m);
    s.external_force = external_forces(c, mesh, m);
    writer = std::make_unique<RunWriter>(partial, m, c.resolved_json, wopt);
    writer->write_frame(m, s);
    writer->write_sample(m, s);
    writer->flush();
  }

  Workspace w;
  auto save_checkpoint = [&] {
    writer->flush();
    CheckpointInfo info;
    info.case_json = c.resolved_json;
    info.run_path = fs::absolute(partial).string();
    info.output_path = fs::absolute(output).string();
    info.run_frames = writer->frames();
    info.run_samples = writer->samples();
    info.dt = dt;
    write_checkpoint(checkpoint_path, s, info);
    result.checkpoint_path = checkpoint_path;
  };

  w.resize(m);
  w.profile = true;
  SignalGuard signals;
  const bool tty = isatty(STDERR_FILENO) != 0;
  Progress progress(log, opt.progress, tty, s.time, t_end);
  using clock = std::chrono::steady_clock;
  auto last_flush = clock::now(), last_checkpoint = clock::now();
  bool interrupted = false;
  const std::int64_t first_step = s.step;
  try {
    while (s.step < end_step) {
      step(m, s, w);
      ++result.steps;
      if (s.step % sample_every == 0) writer->write_sample(m, s);
      if (s.step % frame_every == 0) writer->write_frame(m, s);
      progress.update(s.time, s.pushed_length, s.broken_beams, s.step - first_step);
      const auto now = clock::now();
      if (std::chrono::duration<double>(now - last_flush).count() >= c.output.flush_interval) {
        writer->flush();
        last_flush = now;
      }
      if (c.output.checkpoint_interval > 0 &&
          std::chrono::duration<double>(now - last_checkpoint).count() >= c.output.checkpoint_interval) {
        save_checkpoint();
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
      writer->write_frame(m, s);
      writer->set_status("failed");
      writer->close();
    } catch (...) {
    }
    throw NumericalError(std::string(e.what()) + " at t = " + fmt(s.time) + " s (step " + std::to_string(s.step) +
                         "); the run so far is in '" + partial + "'");
  }
  progress.finish(s.time, s.pushed_length, s.broken_beams, s.step - first_step);

  save_checkpoint();
  writer->set_status(interrupted ? "interrupted" : "complete");
  writer->close();
  writer.reset();
  if (interrupted) {
    result.status = "interrupted";
    result.run_path = partial;
    log << "icesim: interrupted at t = " << fmt(s.time) << " s; run so far in '" << partial << "', resume with --resume "
        << checkpoint_path << "\n";
  } else {
    fs::rename(partial, output);
    write_run_xdmf(output);
    result.status = "complete";
    result.run_path = output;
    double total = 0;
    for (double t : w.stage_seconds) total += t;
    out << "icesim: done: t = " << fmt(s.time) << " s, " << result.steps << " steps, " << s.broken_beams
        << " broken beams\n"
        << "icesim: wrote '" << output << "', '" << fs::path(output).replace_extension(".xdmf").string()
        << "' (ParaView) and checkpoint '" << checkpoint_path << "'\n";
    if (total > 0) {
      out << "icesim: stage time:";
      for (int k = 0; k < stage_count; ++k)
        if (w.stage_seconds[static_cast<size_t>(k)] > 0)
          out << " " << stage_name(k) << " " << fmt(100 * w.stage_seconds[static_cast<size_t>(k)] / total, 3) << "%";
      out << "\n";
    }
  }
  result.state = std::move(s);
  return result;
}

}  // namespace ice
