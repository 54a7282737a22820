#!/usr/bin/env bash
# `make runtime-error`: run time against error. The analytic verification
# scenarios at a sweep of time step, element size and Verlet skin
# (bench_runtime_error), and the Saarinen validation case over a shortened
# horizon at a sweep of time step and skin, on three tessellation seeds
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
# [m] at the case's time step; 0 is the derived default: "0 0.01 0.06").
# Saarinen runs already in OUT are reused, so an interrupted sweep continues.
set -euo pipefail
BIN=${BIN:-build/release/bin}
BENCH=${BENCH:-build/release/bench}
CASE=cases/saarinen2000/case.json
CASE_DT=1e-4  # the case's time.dt
if [ -n "${QUICK:-}" ]; then
  OUT=${OUT:-out/runtime-error-quick}
  UNTIL=${UNTIL:-0.5}
  SEEDS=${SEEDS:-1 2}
  DTS=${DTS:-5e-5 1e-4}
  SKINS=${SKINS:-0 0.06}
  QUICK_FLAG=--quick
else
  OUT=${OUT:-out/runtime-error}
  UNTIL=${UNTIL:-40}
  SEEDS=${SEEDS:-1 2 3}
  DTS=${DTS:-5e-5 1e-4 1.3e-4 1.5e-4}
  SKINS=${SKINS:-0 0.01 0.06}
  QUICK_FLAG=
fi
mkdir -p "$OUT/saarinen"

echo "runtime-error: analytic scenarios -> $OUT/analytic.jsonl"
"$BENCH/bench_runtime_error" $QUICK_FLAG | tee "$OUT/analytic.jsonl.partial"
mv "$OUT/analytic.jsonl.partial" "$OUT/analytic.jsonl"

# One Saarinen run: seed, dt, skin -> a JSON line (its CPU time and icefl's statistics).
saarinen_run() {
  local seed=$1 dt=$2 skin=$3
  local dir="$OUT/saarinen/dt$dt-skin$skin-s$seed"
  if [ ! -f "$dir/result.json" ]; then
    rm -rf "$dir" && mkdir -p "$dir"
    /usr/bin/time -f '%U %S' -o "$dir/time.txt" \
      "$BIN/icesim" "$CASE" -o "$dir/run.h5" --until "$UNTIL" --threads 1 -q \
      --set "mesh.seed=$seed" --set "time.dt=$dt" --set "contact.skin=$skin" --set output.checkpoint_interval=1e9
    "$BIN/icefl" "$dir/run.h5" -o "$dir/fl.csv" --stats --events > "$dir/icefl.log"
    python3 - "$dir" "$seed" "$dt" "$skin" <<'EOF'
import json, sys
d, seed, dt, skin = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
user, system = map(float, open(d + "/time.txt").read().split()[-2:])
st = json.load(open(d + "/fl.stats.json"))
json.dump({"seed": seed, "dt_s": dt, "skin_m": skin, "cpu_s": user + system,
           "max_line_load_kN_per_m": st["max_line_load_kN_per_m"],
           "mean_line_load_kN_per_m": st["mean_line_load_kN_per_m"],
           "events": st["events"], "L_end_m": st["L_end_m"]}, open(d + "/result.json", "w"))
EOF
    rm -f "$dir/run.h5" "$dir/run.xdmf" "$dir/run.ckpt.h5"  # the record is in fl.csv
  fi
  cat "$dir/result.json"; echo
}

echo "runtime-error: Saarinen case to t = $UNTIL s, seeds $SEEDS -> $OUT/saarinen.jsonl"
: > "$OUT/saarinen.jsonl.partial"
for seed in $SEEDS; do
  for dt in $DTS; do saarinen_run "$seed" "$dt" 0 >> "$OUT/saarinen.jsonl.partial"; done
  for skin in $SKINS; do
    [ "$skin" = 0 ] && continue  # the default skin ran above, at the case's dt
    saarinen_run "$seed" "$CASE_DT" "$skin" >> "$OUT/saarinen.jsonl.partial"
  done
done
mv "$OUT/saarinen.jsonl.partial" "$OUT/saarinen.jsonl"
cat "$OUT/saarinen.jsonl"

python3 tests/bench/runtime_error_table.py "$OUT" "${DTS%% *}" "$CASE_DT" "$UNTIL"
