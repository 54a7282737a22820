#!/usr/bin/env bash
# `make validation SCHEDULER=slurm` on a real Slurm (slurm-wlm and munge from
# the Makefile's DEB_PACKAGES): a private munged, slurmctld and slurmd for
# one node on localhost, with their state in a temporary folder, run two
# short validation runs as an array job; one task is warned (SIGUSR1, as
# before a time limit) mid-run, saves its stretch, requeues itself and
# finishes from its checkpoint. Checked: both records are byte for byte the
# same runs made directly with icesim, the warned run has two stretches, and
# the report job started after both tasks and made the report the results
# give. Every daemon started here is stopped by its process id, also on
# failure. A machine that cannot run the daemons fails the test, saying why.
#
#   slurm_array_test.sh SOURCE_DIR BIN_DIR [WAIT]
#
# WAIT [s] bounds the wait for the jobs (default 150; longer for the
# sanitizer builds, whose runs are slower), and a third of it the wait for
# the first run to start.
set -euo pipefail

SRC=$(cd "${1:?usage: slurm_array_test.sh SOURCE_DIR BIN_DIR}" && pwd)
BIN=$(cd "${2:?usage: slurm_array_test.sh SOURCE_DIR BIN_DIR}" && pwd)
UNTIL=3     # simulated seconds per run: a few seconds of wall time each
LIMIT=${3:-150}

fail() { echo "slurm test: FAILED: $*" >&2; exit 1; }
step() { echo "slurm test: [${SECONDS} s] $*"; }
for c in munged munge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v $c > /dev/null || fail "no '$c': install slurm-wlm and munge (make deps; they are in DEB_PACKAGES)"
done
[ "$(id -u)" = 0 ] || fail "slurmd must run as root to start jobs (it does in CI; run ctest as root)"

T=$(mktemp -d /tmp/ice_slurm_XXXXXX)
chmod 711 "$T"  # munged: its socket's folders must be searchable by all
CONF=$T/slurm.conf
export SLURM_CONF=$CONF  # every Slurm command here talks to the private cluster only
PIDS=()    # the daemons
DIRECT=()  # the direct runs

# On any exit: cancel the private cluster's jobs, wait for them to end, then
# stop the daemons started here, newest first, by their ids.
cleanup() {
  local rc=$? pid k
  trap - EXIT
  set +e
  for pid in "${DIRECT[@]}"; do kill -TERM "$pid" 2>/dev/null && wait "$pid"; done
  if [ -f "$CONF" ] && [ "${#PIDS[@]}" -gt 1 ]; then
    scancel --quiet $(squeue -h -o %A 2>/dev/null) 2>/dev/null || true
    for k in $(seq 30); do
      kill -0 "${PIDS[1]}" 2>/dev/null || break  # (slurmctld has gone: nothing to ask)
      [ -z "$(squeue -h 2>/dev/null)" ] && break
      sleep 1
    done
  fi
  for ((k = ${#PIDS[@]} - 1; k >= 0; k--)); do
    pid=${PIDS[k]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  if [ $rc = 0 ]; then
    rm -rf "$T"
  else
    for f in "$T"/log/*; do echo "--- $f (last lines)"; tail -n 15 "$f"; done >&2
    echo "slurm test: its folder is kept: $T" >&2
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 143' INT TERM  # (then cleanup runs too)

# waitfor SECONDS WHAT COMMAND...: until COMMAND succeeds, or fail.
waitfor() {
  local seconds=$1 what=$2 k
  shift 2
  for ((k = 0; k < seconds * 5; k++)); do "$@" && return 0; sleep 0.2; done
  fail "$what (waited $seconds s)"
}

mkdir -p "$T/munge" "$T/log" "$T/state" "$T/spool"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
SOCKET=$T/munge/munge.socket
munged -F --socket="$SOCKET" --key-file="$T/munge/munge.key" --log-file="$T/log/munged.log" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/munged.seed" > "$T/log/munged.out" 2>&1 &
PIDS+=($!)
waitfor 10 "munged did not start (log: $T/log/munged.log)" test -S "$SOCKET"
munge -n -S "$SOCKET" | unmunge -S "$SOCKET" > /dev/null || fail "munge cannot encode and decode a credential"

# Two free TCP ports on localhost for slurmctld and slurmd.
read -r CTLD_PORT SLURMD_PORT < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

# One node, localhost, with more CPUs than the two tasks take: the report
# job could start at once if it did not wait for them. cred_expire: a
# requeued task may start again 10 s after it stopped (default 120 s).
cat > "$CONF" <<EOF
ClusterName=icetest
SlurmctldHost=localhost
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCKET,cred_expire=10
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=600
KillWait=10
SchedulerParameters=sched_interval=1
NodeName=localhost NodeAddr=127.0.0.1 CPUs=4 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -i -f "$CONF" > "$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N localhost -f "$CONF" > "$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
node_idle() { [ "$(sinfo -h -n localhost -o %t 2>/dev/null)" = idle ]; }
waitfor 30 "the node did not come up idle (sinfo: '$(sinfo -h -o '%t %E' 2>&1 | head -n 1)')" node_idle
for pid in "${PIDS[@]}"; do kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) has exited"; done
step "munged, slurmctld and slurmd (pids ${PIDS[*]}) are up, the node is idle"

# The ensemble, submitted as a user does, from the source folder.
RESULTS=$T/results WORK=$T/work OUT=$T/out LOGS=$T/jobs
cd "$SRC"
SUBMIT=$(env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -f cases/saarinen2000/Makefile \
  SCHEDULER=slurm RUNS="e60-s1 e60-s2" UNTIL=$UNTIL THREADS=1 BIN="$BIN" RESULTS="$RESULTS" WORK="$WORK" \
  OUT="$OUT" DISCUSSION= LOGS="$LOGS" TIME=10:00 2>&1) || fail "make validation SCHEDULER=slurm: $SUBMIT"
echo "$SUBMIT"
ARRAY=$(sed -n 's/^submit: array job \([0-9]*\),.*/\1/p' <<< "$SUBMIT")
REPORT=$(sed -n 's/^submit: report job \([0-9]*\),.*/\1/p' <<< "$SUBMIT")
[ -n "$ARRAY" ] && [ -n "$REPORT" ] || fail "submit.sh named no array job and report job"
step "submitted"

# Meanwhile, the same runs made directly with icesim, uninterrupted.
DIRECT=()
for run in e60-s1 e60-s2; do
  "$BIN/icesim" cases/saarinen2000/case.json -o "$T/$run.h5" --set mesh.elements=60 --set mesh.seed="${run#e60-s}" \
    --until $UNTIL --threads 1 -q &
  DIRECT+=($!)
done

# Task 1 is warned once its run is stepping: as at a time limit, it must
# checkpoint, save its stretch, requeue and continue.
# (icesim takes the signal once it steps: then it has a SIGUSR1 handler,
# SigCgt bit 10 in /proc/<pid>/status; before, a background icesim ignores it.)
task1_stepping() {
  local pid line
  # (pgrep only finds it, by its run file's unique path; builtins read the
  # mask, as a scan forking per process is too slow on a loaded machine)
  for pid in $(pgrep -f -- "-o $WORK/e60-s1/stretch-0/run.h5 --threads"); do
    while read -r line; do
      [[ $line == SigCgt:* ]] && (( (0x${line#SigCgt:$'\t'} >> 9) & 1 )) && return 0
    done < "/proc/$pid/status" 2>/dev/null
  done
  return 1
}
waitfor $((LIMIT / 3)) "task 1's run did not start" task1_stepping
sleep 0.3
scancel --signal=USR1 --batch "${ARRAY}_1" || fail "scancel --signal=USR1 --batch ${ARRAY}_1"
step "task 1 warned (SIGUSR1) mid-run"
queue_empty() { [ -z "$(squeue -h)" ]; }
waitfor $LIMIT "the jobs did not finish: $(squeue -h -o '%i %T %r' | tr '\n' ';')" queue_empty
step "the queue is empty"

# job_field JOB FIELD: a field of `scontrol show job` (one line per array task).
job_field() { scontrol -o show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p"; }
[ "$(job_field "$ARRAY" JobState | sort -u)" = COMPLETED ] ||
  fail "the array's tasks ended $(job_field "$ARRAY" JobState | tr '\n' ' ')(log: $LOGS)"
[ "$(job_field "${ARRAY}_1" Restarts)" = 1 ] || fail "task 1 was not requeued once (Restarts=$(job_field "${ARRAY}_1" Restarts))"
[ "$(job_field "${ARRAY}_2" Restarts)" = 0 ] || fail "task 2 was requeued"
[ "$(job_field "$REPORT" JobState)" = COMPLETED ] || fail "the report job ended $(job_field "$REPORT" JobState)"
REPORT_START=$(date -d "$(job_field "$REPORT" StartTime)" +%s)
for end in $(job_field "$ARRAY" EndTime); do
  [ "$REPORT_START" -ge "$(date -d "$end" +%s)" ] || fail "the report job started before a task ended ($end)"
done

# The warned run: a stretch stopped mid-run, then one to the end.
python3 - "$RESULTS/e60-s1/provenance.json" "$UNTIL" <<'EOF' || fail "e60-s1's stretches are not one interrupted, one to the end"
import json, sys
s = json.load(open(sys.argv[1]))["stretches"]
until = float(sys.argv[2])
assert [x["status"] for x in s] == ["interrupted", "paused"], [x["status"] for x in s]
assert 0 < s[0]["t_end_s"] < until and s[1]["t_end_s"] == until, [x["t_end_s"] for x in s]
EOF

step "the jobs' states, restarts and times are right"
# Both records are the uninterrupted runs', byte for byte.
for k in 0 1; do
  run=e60-s$((k + 1))
  wait "${DIRECT[k]}" || fail "the direct run $run failed"
  "$BIN/icefl" "$T/$run.h5" -o "$T/$run.csv" > /dev/null || fail "icefl $run"
  cmp "$RESULTS/$run/record.csv" "$T/$run.csv" || fail "$run's record differs from the direct run's"
done

step "both records are the direct runs', byte for byte"
# The report job's report is the one the final results give (but its date).
make --no-print-directory -f cases/saarinen2000/Makefile report BIN="$BIN" RESULTS="$RESULTS" OUT="$T/check" \
  DISCUSSION= > /dev/null || fail "make report"
[ -f "$OUT/validation.md" ] || fail "the report job wrote no report"
diff <(grep -v '^Generated by' "$OUT/validation.md") <(grep -v '^Generated by' "$T/check/validation.md") ||
  fail "the report job's report is not the final results' report"
step "passed (array job $ARRAY, task 1 requeued once, report job $REPORT after it)"
