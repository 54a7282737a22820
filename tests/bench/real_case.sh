#!/usr/bin/env bash
# The real-case benchmark scenes: checkpoints of the Saarinen validation case
# (cases/saarinen2000/case.json, 1422 elements, seed 1, dt = 1e-4 s, pushed
# at 0.05 m/s), then bench_real_case on each on one and two threads, the
# runs interleaved. Runs are deterministic, so a scene is the same bits on
# any machine:
#   L = 2 m     icesim from t = 0 to t = 40 s (about 10 min on a free core);
#   L = 7.35 m  the validation run e1422-s1's checkpoint at t = 147 s, as
#               committed at acdf0d9 (git show; no simulation);
#   L = 11.29 m its checkpoint at t = 225.8 s, committed at e471cb8.
# The three phases of a run: a sheet just starting to fail, rubble piling up
# on the plane, a large pile (touching pairs 470, 2 036, 3 169 per step).
#
#   tests/bench/real_case.sh [L ...]        default: 2 7 11
#
# Environment: BIN (build/release/bin), BENCH (build/release/bench), OUT
# (out/real-case), STEPS (bench_real_case steps per run, 300), THREADS ("1 2"),
# ROUNDS (interleaved repetitions, 5: this VM's speed jumps between two
# levels from minute to minute, so compare minima), MAKE_ONLY=1 (make the
# scenes, do not time them). A scene already in OUT is reused. Writes
# OUT/L<L>.ckpt.h5, OUT/L<L>-t<threads>-r<round>.json and OUT/summary.md
# (per scene and thread count: min and median ms per step, the stage shares
# of the fastest round, the speed-up of two threads). Record the figures in
# docs/performance.md with the commit and `uptime`.
set -euo pipefail
BIN=${BIN:-build/release/bin}
BENCH=${BENCH:-build/release/bench}
OUT=${OUT:-out/real-case}
STEPS=${STEPS:-300}
THREADS=${THREADS:-1 2}
ROUNDS=${ROUNDS:-5}
CASE=cases/saarinen2000/case.json
CHECKPOINT=cases/saarinen2000/results/e1422-s1/run.ckpt.h5
lengths=("$@")
[ ${#lengths[@]} -gt 0 ] || lengths=(2 7 11)
for L in "${lengths[@]}"; do
  case $L in 2|7|11) ;; *) echo "real_case.sh: error: no scene at L = $L m (2, 7 or 11)" >&2; exit 2 ;; esac
done
whole() { [[ $2 =~ ^[1-9][0-9]*$ ]] || { echo "real_case.sh: error: $1 must be a positive whole number, not '$2'" >&2; exit 2; }; }
whole STEPS "$STEPS"
whole ROUNDS "$ROUNDS"
for n in $THREADS; do whole THREADS "$n"; done
mkdir -p "$OUT"

committed_checkpoint() {  # COMMIT FILE: e1422-s1's checkpoint as committed at COMMIT
  git cat-file blob "$1:$CHECKPOINT" > "$2" 2> /dev/null || {
    rm -f "$2"
    echo "real_case.sh: error: cannot read $CHECKPOINT at commit $1 (the scene needs the repository's history)" >&2
    exit 1
  }
}

make_scene() {  # L -> OUT/L<L>.ckpt.h5
  local L=$1 dir="$OUT/L$1"
  local ckpt="$OUT/L$L.ckpt.h5"
  [ -f "$ckpt" ] && return 0
  case $L in
    2) mkdir -p "$dir"
       "$BIN/icesim" "$CASE" -o "$dir/run.h5" --until 40 --threads 1 -q
       mv "$dir/run.ckpt.h5" "$ckpt.tmp" ;;
    7) committed_checkpoint acdf0d9 "$ckpt.tmp" ;;
    11) committed_checkpoint e471cb8 "$ckpt.tmp" ;;
  esac
  mv "$ckpt.tmp" "$ckpt"
  rm -rf "$dir"
  echo "real_case.sh: made $ckpt"
}

for L in "${lengths[@]}"; do make_scene "$L"; done
[ -n "${MAKE_ONLY:-}" ] && exit 0
rm -f "$OUT"/L*-t*-r*.json  # (rounds of an earlier call would mix with these)
for r in $(seq "$ROUNDS"); do
  for L in "${lengths[@]}"; do
    for n in $THREADS; do
      "$BENCH/bench_real_case" "$OUT/L$L.ckpt.h5" "$STEPS" "$n" > "$OUT/L$L-t$n-r$r.json.tmp"
      mv "$OUT/L$L-t$n-r$r.json.tmp" "$OUT/L$L-t$n-r$r.json"
    done
  done
  echo "real_case.sh: round $r of $ROUNDS done"
done

python3 - "$OUT" "$THREADS" "${lengths[@]}" <<'EOF'
import glob, json, statistics, sys
out, threads, lengths = sys.argv[1], [int(t) for t in sys.argv[2].split()], sys.argv[3:]
lines = ["| L [m] | touching pairs | clipped | threads | ms per step: min | median | rounds | speed-up (min) | stage shares of the fastest round |",
         "|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
notes = []
for L in lengths:
    best, sums = {}, set()
    for n in threads:
        runs = [json.load(open(p)) for p in sorted(glob.glob(f"{out}/L{L}-t{n}-r*.json"))]
        ms = [d["ms_per_step"] for d in runs]
        sums |= {d["checksum"] for d in runs}
        fastest = min(runs, key=lambda d: d["ms_per_step"])
        best[n] = fastest["ms_per_step"]
        shares = ", ".join(f"{k} {100 * v:.0f} %" for k, v in sorted(fastest["stage_share"].items(), key=lambda kv: -kv[1]) if v >= 0.01)
        ps = fastest["per_step"]
        speedup = f"{best[threads[0]] / best[n]:.2f}" if n != threads[0] else ""
        lines.append(f"| {fastest['L_m']:.2f} | {ps['touching']:.0f} | {ps['clipped']:.0f} | {n} | {min(ms):.2f} | "
                     f"{statistics.median(ms):.2f} | {len(ms)} | {speedup} | {shares} |")
    notes.append(f"L{L}: final state checksum {', '.join(sorted(sums))}"
                 + (" (the same on every thread count and round)" if len(sums) == 1 else " (DIFFERENT: not deterministic)"))
lines += [""] + notes
open(f"{out}/summary.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
