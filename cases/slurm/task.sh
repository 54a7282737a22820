#!/usr/bin/env bash
# One Slurm array task of an ensemble (written into the job by submit.sh):
#
#   task.sh RUN [CASE [ICESIM OPTION...]]
#
# runs one stretch of the run with cases/saarinen2000/ensemble.sh (resuming
# from RESULTS/RUN/run.ckpt.h5 if there is one) on SLURM_CPUS_PER_TASK
# threads. SIGUSR1, which the job asks Slurm for before its time limit
# (--signal=B:USR1@<s>), stops the run at the end of its step; the stretch is
# saved and the task requeues itself (scontrol requeue), so that it starts
# again and continues from the checkpoint. SIGTERM (scancel, preemption)
# saves the stretch too, without requeueing: a preempted job is requeued by
# Slurm itself. The environment (BIN, RESULTS, WORK, UNTIL, CASE) is
# ensemble.sh's.
set -uo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
RUN=${1:?usage: task.sh RUN [CASE [ICESIM OPTION...]]}
THREADS=${SLURM_CPUS_PER_TASK:-1}

# ensemble.sh in the background, so that the traps run while it works; it
# takes SIGTERM as its signal to stop (a background script ignores SIGINT).
bash "$HERE/../saarinen2000/ensemble.sh" "$RUN" 0 "$THREADS" "${@:2}" &
PID=$!
WARNED=
trap 'WARNED=yes; kill -TERM "$PID" 2>/dev/null' USR1
trap 'kill -TERM "$PID" 2>/dev/null' TERM
while :; do
  wait "$PID"
  RC=$?
  kill -0 "$PID" 2>/dev/null || break  # (wait returns early when a signal arrives)
done

# Stopped by the warning: saved (0), or stopped before its stretch began
# (143), when there is nothing to save.
if [ -n "$WARNED" ] && { [ "$RC" = 0 ] || [ "$RC" = 143 ]; }; then
  echo "task: $RUN stopped before the time limit; requeueing job ${SLURM_JOB_ID:?} to continue from the checkpoint"
  scontrol requeue "$SLURM_JOB_ID" || { echo "task: $RUN: scontrol requeue failed" >&2; exit 1; }
  exit 0
fi
exit "$RC"
