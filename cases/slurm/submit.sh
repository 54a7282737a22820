#!/usr/bin/env bash
# An ensemble on a Slurm cluster: one array task per run, and a report job
# that starts when every task has finished well (docs/user-guide.md,
# "Running on a cluster").
#
#   cases/slurm/submit.sh [--dry-run] RUNLIST      (RUNLIST "-": standard input)
#
# RUNLIST has one run a line: its name, then its case file and icesim
# options, separated by spaces (no quoting), e.g.
#   h40  cases/saarinen2000/case.json --set ice.thickness=0.040
#   h50  cases/saarinen2000/case.json --set ice.thickness=0.050
# or the name alone for a validation run, e<elements>-s<seed> (what
# `make validation SCHEDULER=slurm` writes). Blank lines and lines starting
# with '#' are skipped. Each task runs task.sh, that is one stretch of
# cases/saarinen2000/ensemble.sh, with SLURM_CPUS_PER_TASK threads: the
# run's record, checkpoint and provenance go to RESULTS/<name>/. WARNING
# seconds before a task's time limit Slurm sends it SIGUSR1 (--signal): the
# run checkpoints and the task requeues itself (--requeue) and continues
# from the checkpoint, as often as it takes; the result is the same bits as
# an uninterrupted run's.
#
# --dry-run prints the two job scripts and the sbatch commands, and submits
# and writes nothing. Otherwise the scripts go to LOGS/ with the jobs' logs.
#
# Environment [default]:
#   JOB      the jobs' name [icesim]; the report job is JOB-report
#   CPUS     CPUs, and so threads, per run [1]
#   TIME     each task's time limit, as sbatch --time [24:00:00]
#   WARNING  seconds before TIME that a task is told to stop [300]
#   SBATCH   further sbatch options, for both jobs, separated by spaces, e.g.
#            "--partition=ice --account=proj42 --mem-per-cpu=2G"
#   SETUP    shell commands both jobs run first, e.g. "module load hdf5"
#   REPORT   the report job's command, run in this folder [none: no report job]
#   LOGS     the job scripts and logs [out/slurm]
#   BIN RESULTS WORK UNTIL CASE
#            as for ensemble.sh [build/release/bin, out/runs, out/ensemble, the case's end,
#            cases/saarinen2000/case.json]
set -euo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
fail() { echo "submit: $*" >&2; exit 1; }

DRY_RUN=
[ "${1:-}" = --dry-run ] && { DRY_RUN=yes; shift; }
[ $# = 1 ] || fail "usage: submit.sh [--dry-run] RUNLIST   (one run a line: NAME [CASE [ICESIM OPTION...]])"
LIST=$1
[ "$LIST" = - ] || [ -f "$LIST" ] || fail "no run list '$LIST'"

JOB=${JOB:-icesim}
CPUS=${CPUS:-1}
TIME=${TIME:-24:00:00}
WARNING=${WARNING:-300}
SBATCH=${SBATCH:-}
SETUP=${SETUP:-}
REPORT=${REPORT:-}
LOGS=${LOGS:-out/slurm}
UNTIL=${UNTIL:-}
[[ $JOB =~ ^[A-Za-z0-9._-]+$ ]] || fail "JOB may have only letters, digits, '.', '_' and '-', not '$JOB'"
[[ $CPUS =~ ^[1-9][0-9]*$ ]] || fail "CPUS must be a whole number of CPUs per run, not '$CPUS'"
[[ $WARNING =~ ^[1-9][0-9]*$ ]] || fail "WARNING must be a whole number of seconds, not '$WARNING'"
[ -n "$DRY_RUN" ] || command -v sbatch > /dev/null || fail "no sbatch here: submit from a Slurm login node (or use --dry-run)"
DIR=$(pwd)
BIN=$(realpath -m "${BIN:-build/release/bin}")
RESULTS=$(realpath -m "${RESULTS:-out/runs}")
WORK=$(realpath -m "${WORK:-out/ensemble}")
CASE=$(realpath -m "${CASE:-$HERE/../saarinen2000/case.json}")
LOGS=$(realpath -m "$LOGS")
[ -x "$BIN/icesim" ] && [ -x "$BIN/icefl" ] || fail "no icesim/icefl in '$BIN' (make build)"

# The runs, checked here rather than in the queue: names, and case files.
RUNS=()
declare -A SEEN
while read -r NAME REST || [ -n "${NAME:-}" ]; do
  [ -z "${NAME:-}" ] || [[ $NAME == \#* ]] && continue
  [[ "$REST" != *[\'\"\\]* ]] || fail "run '$NAME': no quotes or backslashes, please (words are split at spaces)"
  [[ $NAME =~ ^[A-Za-z0-9][A-Za-z0-9._-]*$ ]] || fail "run '$NAME': a name may have only letters, digits, '.', '_' and '-'"
  [ -z "${SEEN[$NAME]:-}" ] || fail "run '$NAME' is listed twice"
  SEEN[$NAME]=1
  if [ -n "$REST" ]; then
    read -r FIRST _ <<< "$REST"
    [ -f "$FIRST" ] || fail "run '$NAME': no case file '$FIRST'"
  else
    [[ $NAME =~ ^e[0-9]+-s[0-9]+$ ]] || fail "run '$NAME': give its case file (only e<elements>-s<seed> runs have one by default)"
  fi
  RUNS+=("$NAME${REST:+ $REST}")
done < <(if [ "$LIST" = - ]; then cat; else cat "$LIST"; fi)
[ ${#RUNS[@]} -gt 0 ] || fail "the run list '$LIST' has no runs"

q() { printf %q "$1"; }  # a word for the job scripts' shell
directives() {  # the options both jobs share
  local o
  for o in $SBATCH; do echo "#SBATCH $o"; done
}

ARRAY_SCRIPT=$(
  cat <<EOF
#!/bin/bash
# $JOB: ${#RUNS[@]} runs, one array task each (cases/slurm/submit.sh).
#SBATCH --job-name=$JOB
#SBATCH --array=1-${#RUNS[@]}
#SBATCH --cpus-per-task=$CPUS
#SBATCH --time=$TIME
#SBATCH --signal=B:USR1@$WARNING
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=$LOGS/$JOB-%A_%a.log
$(directives)
cd $(q "$DIR")
$SETUP
export BIN=$(q "$BIN") RESULTS=$(q "$RESULTS") WORK=$(q "$WORK") UNTIL=$(q "$UNTIL") CASE=$(q "$CASE")
RUNS=(
$(printf "  '%s'\n" "${RUNS[@]}")
)
exec bash $(q "$HERE/task.sh") \${RUNS[SLURM_ARRAY_TASK_ID - 1]}
EOF
)
REPORT_SCRIPT=$(
  cat <<EOF
#!/bin/bash
# $JOB-report: after every task of $JOB has finished well (cases/slurm/submit.sh).
#SBATCH --job-name=$JOB-report
#SBATCH --cpus-per-task=1
#SBATCH --time=1:00:00
#SBATCH --output=$LOGS/$JOB-report-%j.log
$(directives)
cd $(q "$DIR")
$SETUP
$REPORT
EOF
)

REPORT_SUBMIT="sbatch --parsable --dependency=afterok:<array job> --kill-on-invalid-dep=yes $LOGS/$JOB-report.sbatch"
if [ -n "$DRY_RUN" ]; then
  echo "# $LOGS/$JOB.sbatch"
  echo "$ARRAY_SCRIPT"
  echo
  if [ -n "$REPORT" ]; then
    echo "# $LOGS/$JOB-report.sbatch"
    echo "$REPORT_SCRIPT"
    echo
  fi
  echo "# submit.sh --dry-run: nothing written or submitted; it would run:"
  echo "#   sbatch --parsable $LOGS/$JOB.sbatch"
  [ -z "$REPORT" ] || echo "#   $REPORT_SUBMIT"
  exit 0
fi

mkdir -p "$RESULTS" "$WORK" "$LOGS"
echo "$ARRAY_SCRIPT" > "$LOGS/$JOB.sbatch"
# The jobs get this environment (sbatch --export=ALL), but make's own
# variables: from `make validation` they would reach the report's make.
sbatch() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL sbatch "$@"; }
ARRAY=$(sbatch --parsable "$LOGS/$JOB.sbatch") || fail "sbatch refused $LOGS/$JOB.sbatch"
ARRAY=${ARRAY%%;*}  # (--parsable: "id" or "id;cluster")
echo "submit: array job $ARRAY, ${#RUNS[@]} runs; logs in $LOGS/$JOB-${ARRAY}_<task>.log"
if [ -n "$REPORT" ]; then
  echo "$REPORT_SCRIPT" > "$LOGS/$JOB-report.sbatch"
  REPORT_JOB=$(sbatch --parsable --dependency=afterok:"$ARRAY" --kill-on-invalid-dep=yes "$LOGS/$JOB-report.sbatch") ||
    fail "sbatch refused $LOGS/$JOB-report.sbatch (array job $ARRAY is queued: scancel $ARRAY)"
  echo "submit: report job ${REPORT_JOB%%;*}, after every task of $ARRAY has finished well"
fi
