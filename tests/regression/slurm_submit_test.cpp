// The Slurm job scripts cases/slurm/submit.sh writes, without a Slurm
// (--dry-run); slurm_array_test.sh runs them on one.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "cli_support.hpp"

using namespace ice::test;
namespace fs = std::filesystem;

namespace {

CommandResult submit(const std::string& env, const std::string& args) {
  return run_command("cd " + std::string(ICE_SOURCE_DIR) + " && env BIN=" + ICE_BINARY_DIR + "/bin " + env +
                     " bash cases/slurm/submit.sh " + args);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("submit.sh --dry-run: the array job, its warning and requeue, and the report job after it",
          "[regression][slurm]") {
  TempDir dir("ice_slurm_submit_");
  {
    std::ofstream list(dir / "runs.txt");
    list << "# a sweep\n"
            "h40 cases/saarinen2000/case.json --set ice.thickness=0.040\n"
            "\n"
            "e1422-s2\n";
  }
  const std::string env = "LOGS=" + (dir / "logs") + " RESULTS=" + (dir / "results") + " CPUS=4 TIME=12:00:00 WARNING=600" +
                          " SBATCH='--partition=ice --account=proj42' SETUP='module load hdf5' REPORT='echo done'";
  const CommandResult r = submit(env, "--dry-run " + (dir / "runs.txt"));
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string& s = r.output;
  CHECK(has(s, "#SBATCH --array=1-2\n"));
  CHECK(has(s, "#SBATCH --cpus-per-task=4\n"));
  CHECK(has(s, "#SBATCH --time=12:00:00\n"));
  CHECK(has(s, "#SBATCH --signal=B:USR1@600\n"));
  CHECK(has(s, "#SBATCH --requeue\n"));
  CHECK(has(s, "#SBATCH --partition=ice\n#SBATCH --account=proj42\n"));
  CHECK(has(s, "\nmodule load hdf5\n"));
  CHECK(has(s, "  'h40 cases/saarinen2000/case.json --set ice.thickness=0.040'\n  'e1422-s2'\n)\n"));
  CHECK(has(s, "/cases/slurm/task.sh ${RUNS[SLURM_ARRAY_TASK_ID - 1]}\n"));
  CHECK(has(s, "#SBATCH --job-name=icesim-report\n"));
  CHECK(has(s, "\necho done\n"));
  CHECK(has(s, "sbatch --parsable --dependency=afterok:<array job> --kill-on-invalid-dep=yes"));
  CHECK(dir.files() == 1);  // the run list alone: nothing written

  // Bad input: one line naming what is wrong, exit status 1, nothing written.
  const CommandResult no_case = run_command("echo 'x1 no_such.json' | env BIN=" + std::string(ICE_BINARY_DIR) +
                                            "/bin bash " + ICE_SOURCE_DIR + "/cases/slurm/submit.sh --dry-run -");
  CHECK(no_case.status == 1);
  CHECK(no_case.output == "submit: run 'x1': no case file 'no_such.json'\n");
  const CommandResult no_name = run_command("echo 'x1' | env BIN=" + std::string(ICE_BINARY_DIR) + "/bin bash " +
                                            ICE_SOURCE_DIR + "/cases/slurm/submit.sh --dry-run -");
  CHECK(no_name.status == 1);
  CHECK(no_name.output == "submit: run 'x1': give its case file (only e<elements>-s<seed> runs have one by default)\n");
  const CommandResult bad_cpus = submit("CPUS=0", "--dry-run " + (dir / "runs.txt"));
  CHECK(bad_cpus.status == 1);
  CHECK(bad_cpus.output == "submit: CPUS must be a whole number of CPUs per run, not '0'\n");
  CHECK(dir.files() == 1);

  // make validation: SCHEDULER is empty or slurm.
  const CommandResult pbs = run_command("env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -f " +
                                        std::string(ICE_SOURCE_DIR) + "/cases/saarinen2000/Makefile SCHEDULER=pbs");
  CHECK(pbs.status != 0);
  CHECK(has(pbs.output, "validation: SCHEDULER must be empty (run here) or slurm, not 'pbs'\n"));
}
