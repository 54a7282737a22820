#!/usr/bin/env bash
# One stretch of one validation-ensemble run, kept in the repository so that
# the run outlives the machine (docs/validation.md; docs/user-guide.md, "Validation"):
#
#   ensemble.sh RUN [MINUTES] [THREADS]      e.g. ensemble.sh e1422-s1 150 1
#   ensemble.sh RUN MINUTES THREADS CASE [ICESIM OPTION...]
#                                            e.g. ensemble.sh h60 0 1 case.json --set ice.thickness=0.06
#
# RUN is e<elements>-s<seed> (the validation case, CASE, with that mesh), or
# any name (letters, digits, . _ -) when the case file and icesim's options
# for the run (--set, --mesh, --force; not -o, --threads, --until or
# --resume, which this script sets) follow. The run's committed state is in
# $RESULTS/RUN/: record.csv (the F-L record so far, every load sample, icefl's
# columns), run.ckpt.h5 (the latest checkpoint while the run is unfinished)
# and provenance.json (the case, and every stretch: commit, times, steps,
# wall time, threads, machine). A stretch resumes from run.ckpt.h5 (or starts
# the run), runs for at most MINUTES of wall time (default: to the end), and
# then appends its samples to record.csv, replaces the checkpoint and adds
# itself to provenance.json. Its run file, with the frames for icerender,
# stays in $WORK/RUN/stretch-K/ on this machine only, with its log (progress
# every 10 s). Commit $RESULTS/RUN
# after each stretch. A stretch that fails changes nothing in $RESULTS.
#
# Environment: BIN (build/release/bin), RESULTS (this folder's results/),
# WORK (out/ensemble), CASE (this folder's case.json), UNTIL (end time [s];
# default the case's 330 s).
set -euo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
RUN=${1:?usage: ensemble.sh RUN [MINUTES] [THREADS] [CASE [ICESIM OPTION...]]   (RUN: e<elements>-s<seed>, e.g. e1422-s1)}
MINUTES=${2:-0}
THREADS=${3:-0}
ARGS=("${@:4}")  # the run's case and options, if given
BIN=${BIN:-build/release/bin}
RESULTS=${RESULTS:-$HERE/results}
WORK=${WORK:-out/ensemble}
CASE=${CASE:-$HERE/case.json}
UNTIL=${UNTIL:-}

fail() { echo "ensemble: $RUN: $*" >&2; exit 1; }
if [ ${#ARGS[@]} -gt 0 ]; then
  [[ $RUN =~ ^[A-Za-z0-9][A-Za-z0-9._-]*$ ]] || fail "the run's name may have only letters, digits, '.', '_' and '-'"
  [ -f "${ARGS[0]}" ] || fail "no case file '${ARGS[0]}'"
else
  [[ $RUN =~ ^e([0-9]+)-s([0-9]+)$ ]] || fail "the run's name must be e<elements>-s<seed>, e.g. e1422-s1 (or give its case file)"
  ARGS=("$CASE" --set mesh.elements="${BASH_REMATCH[1]}" --set mesh.seed="${BASH_REMATCH[2]}")
fi
[[ $MINUTES =~ ^[0-9]+$ ]] || fail "MINUTES must be a whole number of minutes (0: to the end), not '$MINUTES'"
[[ $THREADS =~ ^[0-9]+$ ]] || fail "THREADS must be a whole number (0: all cores), not '$THREADS'"
[ -x "$BIN/icesim" ] && [ -x "$BIN/icefl" ] || fail "no icesim/icefl in '$BIN' (make build)"
BIN=$(cd "$BIN" && pwd)
# The commit the binary was built from ("+changes": from a modified tree).
COMMIT=$("$BIN/icesim" --version | sed -n 's/.*commit \([^ ]*\).*/\1/p')
[ -n "$COMMIT" ] || fail "'$BIN/icesim --version' names no commit"

R=$RESULTS/$RUN
mkdir -p "$R" "$WORK/$RUN"
W=$(cd "$WORK/$RUN" && pwd)
if [ "$(python3 "$HERE/provenance.py" reached "$R/provenance.json" "$UNTIL")" = yes ]; then
  echo "ensemble: $RUN is up to date (t = $(tail -n 1 "$R/record.csv" | cut -d, -f1) s)"
  exit 0
fi
K=$(python3 "$HERE/provenance.py" count "$R/provenance.json")
S=$W/stretch-$K
rm -rf "$S"
mkdir -p "$S"

UNTIL_OPT=()
[ -n "$UNTIL" ] && UNTIL_OPT=(--until "$UNTIL")
if [ -f "$R/run.ckpt.h5" ]; then
  # The checkpoint alone in a fresh folder: icesim starts a new run file at
  # its time, whose samples continue record.csv.
  cp "$R/run.ckpt.h5" "$S/run.ckpt.h5"
  CMD=("$BIN/icesim" --resume "$S/run.ckpt.h5" --threads "$THREADS" "${UNTIL_OPT[@]}")
else
  [ "$K" = 0 ] || fail "provenance.json lists $K stretches but there is no run.ckpt.h5 to continue from"
  CMD=("$BIN/icesim" "${ARGS[@]}" -o "$S/run.h5" --threads "$THREADS" "${UNTIL_OPT[@]}")
fi
# The resolved case and time step, for provenance.json.
"${CMD[@]}" --check > "$S/check.txt" || fail "icesim --check failed"

echo "ensemble: $RUN stretch $K: ${CMD[*]}"
START=$(date -u +%Y-%m-%dT%H:%M:%SZ)
T0=$(date +%s)
# SIGINT at the time limit: icesim finishes its step and checkpoints. Ctrl-C
# or SIGTERM to this script does the same, and the stretch is still saved
# below: icesim runs in the background, the signal is passed on to it, and
# the script waits for it to finish.
LIMIT=()
[ "$MINUTES" -gt 0 ] && LIMIT=(timeout --preserve-status --signal=INT --kill-after=600 "${MINUTES}m")
set +e
"${LIMIT[@]}" "${CMD[@]}" 2> "$S/log.txt" &
PID=$!
trap 'kill -INT "$PID" 2>/dev/null' INT TERM
while :; do
  wait "$PID"
  RC=$?
  kill -0 "$PID" 2>/dev/null || break  # (wait returns early when a signal arrives)
done
# A signal from here on (say a second one) must not stop the saving below
# halfway: it is ignored.
trap '' INT TERM
set -e
WALL=$(( $(date +%s) - T0 ))
END=$(date -u +%Y-%m-%dT%H:%M:%SZ)
case $RC in
  0) STATUS=complete; RUNFILE=$S/run.h5 ;;  # provenance.py: paused if short of the case's end
  130) STATUS=interrupted; RUNFILE=$S/run.h5.partial ;;
  *) tail -n 3 "$S/log.txt" >&2; fail "icesim exited with status $RC (log: $S/log.txt); $R is unchanged" ;;
esac
[ -f "$S/run.ckpt.h5" ] || fail "icesim left no checkpoint in $S; $R is unchanged"

# This stretch's samples, then the whole record and the state, each written
# beside its final name and renamed, so $R never holds half of a stretch.
"$BIN/icefl" "$RUNFILE" -o "$S/fl.csv" > /dev/null
python3 "$HERE/provenance.py" append "$R" "$S" "$RUN" "$STATUS" "$START" "$END" "$WALL" "$THREADS" "$COMMIT" "${ARGS[@]}"
echo "ensemble: $RUN stretch $K ended ($STATUS) after ${WALL} s wall time, at t = $(tail -n 1 "$R/record.csv" | cut -d, -f1) s"
