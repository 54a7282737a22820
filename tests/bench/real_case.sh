#!/usr/bin/env bash
# The real-case benchmark scenes: checkpoints of the Saarinen validation case
# (cases/saarinen2000/case.json, 1422 elements, seed 1, dt = 1e-4 s, pushed
# at 0.05 m/s) at L = 2, 5 and 10 m, then bench_real_case on each on one and
# two threads. Results are deterministic, so the scenes are the same bits on
# any machine for a given commit of the code:
#   L = 2 m   from t = 0 to t = 40 s (minutes of wall time);
#   L = 5 m   from t = 0 to t = 100 s (no committed checkpoint is earlier;
#             about an hour on a free core);
#   L = 10 m  resumed from the validation checkpoint committed at 7f981dc
#             (cases/saarinen2000/results/e1422-s1/run.ckpt.h5, t = 160.9 s)
#             to t = 200 s (about an hour: a step costs about 10 ms of CPU
#             time there).
#
#   tests/bench/real_case.sh [L ...]        default: 2 5 10
#
# Environment: BIN (build/release/bin), BENCH (build/release/bench), OUT
# (out/real-case), STEPS (bench_real_case steps, 2000), THREADS ("1 2"),
# MAKE_ONLY=1 (make the checkpoints, do not time them). A checkpoint already
# in OUT is reused. Writes OUT/L<L>.ckpt.h5 and OUT/L<L>-t<threads>.json.
# Record the figures in docs/performance.md with the commit and `uptime`.
set -euo pipefail
BIN=${BIN:-build/release/bin}
BENCH=${BENCH:-build/release/bench}
OUT=${OUT:-out/real-case}
STEPS=${STEPS:-2000}
THREADS=${THREADS:-1 2}
CASE=cases/saarinen2000/case.json
L10_COMMIT=7f981dc
L10_CHECKPOINT=cases/saarinen2000/results/e1422-s1/run.ckpt.h5
lengths=("$@")
[ ${#lengths[@]} -gt 0 ] || lengths=(2 5 10)
for L in "${lengths[@]}"; do
  case $L in 2|5|10) ;; *) echo "real_case.sh: error: no scene at L = $L m (2, 5 or 10)" >&2; exit 2 ;; esac
done
mkdir -p "$OUT"

make_scene() {  # L -> OUT/L<L>.ckpt.h5
  local L=$1 dir="$OUT/L$1"
  local ckpt="$OUT/L$L.ckpt.h5"
  [ -f "$ckpt" ] && return 0
  mkdir -p "$dir"
  case $L in
    2) "$BIN/icesim" "$CASE" -o "$dir/run.h5" --until 40 --threads 1 -q ;;
    5) "$BIN/icesim" "$CASE" -o "$dir/run.h5" --until 100 --threads 1 -q ;;
    10)
      git show "$L10_COMMIT:$L10_CHECKPOINT" > "$dir/start.ckpt.h5"
      "$BIN/icesim" --resume "$dir/start.ckpt.h5" -o "$dir/run.h5" --checkpoint "$dir/run.ckpt.h5" \
        --until 200 --threads 1 -q ;;
  esac
  mv "$dir/run.ckpt.h5" "$ckpt"
  echo "real_case.sh: made $ckpt"
}

for L in "${lengths[@]}"; do
  make_scene "$L"
  [ -n "${MAKE_ONLY:-}" ] && continue
  for n in $THREADS; do
    "$BENCH/bench_real_case" "$OUT/L$L.ckpt.h5" "$STEPS" "$n" | tee "$OUT/L$L-t$n.json"
  done
done
