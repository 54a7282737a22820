#!/usr/bin/env bash
# `make bench`: runs every benchmark in BENCH_DIR, one after the other, on one
# core each (taskset when present) so figures are comparable; results go to
# out/bench/<name>.json and a console summary. Record figures you quote in
# docs/performance.md with this command and the commit.
set -euo pipefail
DIR=${1:?usage: run.sh BENCH_DIR}
OUT=out/bench
mkdir -p "$OUT"
PIN=(); command -v taskset >/dev/null && PIN=(taskset -c 0)
for b in "$DIR"/*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  # Scene programs with their own arguments and scripts, not Google Benchmark
  # programs: run them as their headers say (real_case.sh, runtime_error.sh;
  # bench_core_to_core needs both cores).
  case "$name" in bench_core_to_core|bench_crushed_pairs|bench_halo|bench_overlap_drift|bench_real_case|bench_runtime_error) continue ;; esac
  echo "== $name"
  "${PIN[@]}" "$b" --benchmark_out="$OUT/$name.json" --benchmark_out_format=json ${BENCH_ARGS:-}
done
echo "bench: results in $OUT/"
