#!/usr/bin/env bash
# What a busy neighbour core costs: the same one-thread work alone on CPU 0,
# then two copies at once, one pinned to each CPU (docs/performance.md, "Two
# threads, measured again"). If the copies run as fast as one alone, the
# cores share no clock, cache or memory bandwidth limit that this work meets,
# and what two threads of one run lose is the lines they pass to each other.
#
#   tests/bench/neighbour_penalty.sh CHECKPOINT      e.g. out/real-case/L11.ckpt.h5
#
# Environment: BENCH (build/release/bench), ROUNDS (3). Needs two CPUs and
# taskset; run with the machine otherwise idle. Prints, per round, the
# crushed pair's ns (bench_crushed_pairs CHECKPOINT 20 3) and the real
# case's ms per step (bench_real_case CHECKPOINT 300 1), alone and each of both.
set -euo pipefail
CKPT=${1:?usage: neighbour_penalty.sh CHECKPOINT (a real-case scene: tests/bench/real_case.sh makes them)}
BENCH=${BENCH:-build/release/bench}
ROUNDS=${ROUNDS:-3}
[ -f "$CKPT" ] || { echo "neighbour_penalty.sh: error: no checkpoint '$CKPT'" >&2; exit 2; }
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "neighbour_penalty.sh: error: ROUNDS must be a positive whole number, not '$ROUNDS'" >&2; exit 2; }
command -v taskset > /dev/null || { echo "neighbour_penalty.sh: error: needs taskset (util-linux)" >&2; exit 2; }
[ "$(nproc)" -ge 2 ] || { echo "neighbour_penalty.sh: error: needs two CPUs" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

crushed() { taskset -c "$1" "$BENCH/bench_crushed_pairs" "$CKPT" 20 3 | grep -o '"ns_per_crushed_pair": [0-9.]*' | awk '{print $2}'; }
real() { taskset -c "$1" "$BENCH/bench_real_case" "$CKPT" 300 1 | grep -o '"ms_per_step": [0-9.]*' | awk '{print $2}'; }
for r in $(seq "$ROUNDS"); do
  alone_c=$(crushed 0)
  crushed 0 > "$tmp/c0" & crushed 1 > "$tmp/c1"; wait
  alone_r=$(real 0)
  real 0 > "$tmp/r0" & real 1 > "$tmp/r1"; wait
  echo "round $r: crushed pair [ns] alone $alone_c, both $(cat "$tmp/c0") $(cat "$tmp/c1");" \
       "real case [ms per step] alone $alone_r, both $(cat "$tmp/r0") $(cat "$tmp/r1")"
done
