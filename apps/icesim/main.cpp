// icesim: run an ice-structure case. Argument parsing only; the work is
// ice::run_case (libice/src/run/run_case.cpp).
#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <string>

#include "ice/run_case.hpp"
#include "ice/step.hpp"
#include "ice/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "icesim: run a 3D FEM-DEM simulation of an ice sheet against a structure.\n"
      "Reads a JSON case (SI units: m, kg, s, N, Pa; keys, units and defaults in docs/user-guide.md),\n"
      "writes run.h5 (frames, loads, energies; docs/file-formats.md) and run.xdmf (open it in ParaView).\n"
      "The run file is written as <out>.partial and renamed when the run completes; a checkpoint\n"
      "<out stem>.ckpt.h5 is written every output.checkpoint_interval seconds of wall time, at the end\n"
      "and on Ctrl-C / SIGTERM / SIGUSR1 (which stop the run cleanly, exit status 130; SIGUSR1 is a batch\n"
      "scheduler's warning before a time limit, e.g. Slurm's --signal=USR1@300).\n\n"
      "Examples:\n"
      "  icesim cases/saarinen2000/case.json --check\n"
      "  icesim cases/saarinen2000/case.json --mesh mesh.h5 -o run.h5 --until 10\n"
      "  icesim --resume run.ckpt.h5 --until 60\n"
      "  icesim case.json --set beams.youngs_modulus=80e6 --set structures.0.angle_deg=45\n",
      "icesim"};
  ice::RunOptions o;
  app.add_option("case", o.case_path, "case file (JSON); optional with --resume")->check(CLI::ExistingFile);
  app.add_option("--mesh", o.mesh, "mesh file from icemesh (overrides mesh.file; else the case's mesh options generate one)")
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", o.output, "run file to write [default: run.h5]");
  app.add_option("--checkpoint", o.checkpoint, "checkpoint file [default: <output stem>.ckpt.h5]");
  app.add_option("--threads", o.threads, "OpenMP threads (results are identical for any count) [default: all]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--until", o.until, "stop at this simulated time [s] [default: time.duration]")
      ->check(CLI::PositiveNumber);
  app.add_option("--set", o.sets, "override a case key: key.path=value (JSON value), e.g. time.dt=5e-5; repeatable");
  app.add_flag("--check", o.check, "print the resolved case, the counts and dt as a fraction of the stable limit; do not run");
  app.add_option("--resume", o.resume, "continue bit for bit from a checkpoint (its case is used)")->check(CLI::ExistingFile);
  app.add_flag("--force", o.force, "accept a time.dt above the estimated stable limit");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress and no summary (warnings and errors still go to stderr)");
  bool output_given = false;
  app.set_version_flag("--version", std::string("icesim ") + ice::code_version() + ", commit " + ice::code_commit());
  try {
    app.parse(argc, argv);
    output_given = app.count("--output") > 0;
    if (o.case_path.empty() && o.resume.empty()) throw CLI::RequiredError("case (or --resume)");
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "icesim: error: " << e.what() << " (see icesim --help)\n";
    return 2;
  }
  if (!o.resume.empty() && !output_given) o.output.clear();  // the checkpoint's output
  o.progress = !quiet;
  // -q: no summary either (the --check report is what was asked for);
  // warnings and errors still go to stderr.
  std::ostringstream discarded;
  if (quiet && !o.check) o.out = &discarded;
  try {
    const ice::RunResult r = ice::run_case(o);
    return r.status == "interrupted" ? 130 : 0;
  } catch (const ice::Error& e) {
    std::cerr << "icesim: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "icesim: error: " << e.what() << "\n";
    return 1;
  }
}
