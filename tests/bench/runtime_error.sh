#!/usr/bin/env bash
# `make runtime-error`: run time against error. The analytic verification
# scenarios at a sweep of time step, element size and Verlet skin
# (bench_runtime_error), and the Saarinen validation case over a shortened
# horizon at a sweep of time step, skin and overlap refresh, on three tessellation seeds
# each: max and mean line load and the number of peak events (icefl) against
# a reference at the finest time step, with the spread between seeds as the
# yardstick. Writes OUT/table.md and OUT/runtime_error.png (error against
# CPU time, the defaults marked), from OUT/analytic.jsonl and
# OUT/saarinen.jsonl. One thread per run, runs one after the other.
#
#   tests/bench/runtime_error.sh            the full sweep (hours: docs/performance.md)
#   QUICK=1 tests/bench/runtime_error.sh    a tiny sweep, a minute or two: checks the pipeline
#
# Environment: BIN (build/release/bin), BENCH (build/release/bench), OUT
# (out/runtime-error; out/runtime-error-quick with QUICK=1), UNTIL (the
# Saarinen horizon [s]: 40, L = 2 m), SEEDS ("1 2 3"), DTS (time steps [s];
# the first is the reference: "5e-5 1e-4 1.3e-4 1.5e-4"), SKINS (contact.skin
# [m] at the case's time step; 0 is the derived default: "0 0.01 0.06"),
# REFRESHES (contact.overlap_refresh_steps at the case's time step; 1 is
# the default, every overlap exact: "1 4"),
# RUNS (the Saarinen runs' folder: cases/saarinen2000/runtime-error, which is
# committed, so an interrupted sweep continues from a clone on any machine;
# OUT/saarinen with QUICK=1). A run already in RUNS is reused. Each run keeps
# result.json: icefl's statistics (the maximum line load unfiltered and
# after the validation report's 1 Hz low-pass), the CPU time, the SHA-256 of
# its F-L record, the commit and the machine that ran it; and the record
# itself, fl.csv.gz, so a measure can be taken again without rerunning.
set -euo pipefail
BIN=${BIN:-build/release/bin}
BENCH=${BENCH:-build/release/bench}
CASE=cases/saarinen2000/case.json
CASE_DT=1e-4  # the case's time.dt
LOWPASS_HZ=1  # the validation report's low-pass before its maxima (cases/saarinen2000/report.py)
if [ -n "${QUICK:-}" ]; then
  OUT=${OUT:-out/runtime-error-quick}
  RUNS=${RUNS:-$OUT/saarinen}
  UNTIL=${UNTIL:-0.5}
  SEEDS=${SEEDS:-1 2}
  DTS=${DTS:-5e-5 1e-4}
  SKINS=${SKINS:-0 0.06}
  REFRESHES=${REFRESHES:-1 4}
  QUICK_FLAG=--quick
else
  OUT=${OUT:-out/runtime-error}
  RUNS=${RUNS:-cases/saarinen2000/runtime-error}
  UNTIL=${UNTIL:-40}
  SEEDS=${SEEDS:-1 2 3}
  DTS=${DTS:-5e-5 1e-4 1.3e-4 1.5e-4}
  SKINS=${SKINS:-0 0.01 0.06}
  REFRESHES=${REFRESHES:-1 4}
  QUICK_FLAG=
fi
mkdir -p "$OUT" "$RUNS"

echo "runtime-error: analytic scenarios -> $OUT/analytic.jsonl"
"$BENCH/bench_runtime_error" $QUICK_FLAG | tee "$OUT/analytic.jsonl.partial"
mv "$OUT/analytic.jsonl.partial" "$OUT/analytic.jsonl"

# The commit the binaries were built from ("+changes": from a modified tree).
COMMIT=$("$BIN/icesim" --version | sed -n 's/.*commit \([^ ]*\).*/\1/p')
MACHINE="$(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -n 1)"

# One Saarinen run: seed, dt, skin, refresh -> a JSON line (its CPU time and
# icefl's statistics). Made in OUT/scratch, its result.json moved into RUNS
# when complete. (The runs at refresh 1 keep the names they had before the
# refresh was swept.)
saarinen_run() {
  local seed=$1 dt=$2 skin=$3 refresh=$4
  local name="dt$dt-skin$skin-s$seed"
  [ "$refresh" = 1 ] || name="dt$dt-skin$skin-refresh$refresh-s$seed"
  local dir="$RUNS/until$UNTIL-$name"
  if [ ! -f "$dir/result.json" ]; then
    local final=$dir load
    dir="$OUT/scratch/$name"
    rm -rf "$dir" && mkdir -p "$dir"
    load=$(cut -d ' ' -f 1 /proc/loadavg)
    /usr/bin/time -f '%U %S' -o "$dir/time.txt" \
      "$BIN/icesim" "$CASE" -o "$dir/run.h5" --until "$UNTIL" --threads 1 -q \
      --set "mesh.seed=$seed" --set "time.dt=$dt" --set "contact.skin=$skin" \
      --set "contact.overlap_refresh_steps=$refresh" --set output.checkpoint_interval=1e9
    "$BIN/icefl" "$dir/run.h5" -o "$dir/fl.csv" --stats --events > "$dir/icefl.log"
    "$BIN/icefl" "$dir/run.h5" -o "$dir/filtered.csv" --stats --lowpass "$LOWPASS_HZ" >> "$dir/icefl.log"
    python3 - "$dir" "$seed" "$dt" "$skin" "$COMMIT" "$MACHINE" "$load" "$(cut -d ' ' -f 1 /proc/loadavg)" "$LOWPASS_HZ" \
      "$refresh" <<'EOF'
import hashlib, json, sys
d, seed, dt, skin = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
user, system = map(float, open(d + "/time.txt").read().split()[-2:])
st = json.load(open(d + "/fl.stats.json"))
filtered = json.load(open(d + "/filtered.stats.json"))
with open(d + "/fl.csv", "rb") as f:
    record = hashlib.sha256(f.read()).hexdigest()
json.dump({"seed": seed, "dt_s": dt, "skin_m": skin, "overlap_refresh_steps": int(sys.argv[10]),
           "cpu_s": user + system,
           "max_line_load_kN_per_m": st["max_line_load_kN_per_m"],
           "max_line_load_filtered_kN_per_m": filtered["max_line_load_kN_per_m"],
           "lowpass_Hz": float(sys.argv[9]),
           "mean_line_load_kN_per_m": st["mean_line_load_kN_per_m"],
           "events": st["events"], "L_end_m": st["L_end_m"], "record_sha256": record,
           "commit": sys.argv[5], "machine": sys.argv[6],
           "load_average_start_end": [float(sys.argv[7]), float(sys.argv[8])]},
          open(d + "/result.json", "w"))
EOF
    gzip -n -9 "$dir/fl.csv"
    mkdir -p "$final" && mv "$dir/fl.csv.gz" "$final/" && mv "$dir/result.json" "$final/" && rm -rf "$dir"
    dir=$final
  fi
  cat "$dir/result.json"; echo
}

echo "runtime-error: Saarinen case to t = $UNTIL s, seeds $SEEDS -> $OUT/saarinen.jsonl"
: > "$OUT/saarinen.jsonl.partial"
for seed in $SEEDS; do
  for dt in $DTS; do saarinen_run "$seed" "$dt" 0 1 >> "$OUT/saarinen.jsonl.partial"; done
  for skin in $SKINS; do
    [ "$skin" = 0 ] && continue  # the default skin ran above, at the case's dt
    saarinen_run "$seed" "$CASE_DT" "$skin" 1 >> "$OUT/saarinen.jsonl.partial"
  done
  for refresh in $REFRESHES; do
    [ "$refresh" = 1 ] && continue  # (likewise)
    saarinen_run "$seed" "$CASE_DT" 0 "$refresh" >> "$OUT/saarinen.jsonl.partial"
  done
done
mv "$OUT/saarinen.jsonl.partial" "$OUT/saarinen.jsonl"
cat "$OUT/saarinen.jsonl"

python3 tests/bench/runtime_error_table.py "$OUT" "$RUNS" "${DTS%% *}" "$CASE_DT" "$UNTIL"
