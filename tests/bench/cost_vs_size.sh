#!/usr/bin/env bash
# Cost against size on the real case: the Saarinen validation case
# (cases/saarinen2000/case.json, dt = 1e-4 s) meshed at several element
# counts and run from t = 0 over a short horizon (the sheet reaching the plane
# and starting to ride up), on one and two threads. Per run: icesim's own
# summary (steps/s over the stepping, output included; share of each
# stage); per size: the cost per step and per element-step (wall time); across sizes: the exponent p of
# cost per step ~ elements^p (least squares in log-log).
#
#   tests/bench/cost_vs_size.sh [ELEMENTS ...]      default: 1422 3500 9000
#
# Environment: BIN (build/release/bin), OUT (out/cost-vs-size), UNTIL
# (horizon [s], 2), THREADS ("1 2"). Writes OUT/e<N>-t<threads>.log (icesim's
# summary) and OUT/table.md. Record the figures in docs/performance.md with
# the commit and `uptime`.
set -euo pipefail
BIN=${BIN:-build/release/bin}
OUT=${OUT:-out/cost-vs-size}
UNTIL=${UNTIL:-2}
THREADS=${THREADS:-1 2}
CASE=cases/saarinen2000/case.json
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(1422 3500 9000)
for n in "${sizes[@]}"; do
  [[ $n =~ ^[0-9]+$ ]] || { echo "cost_vs_size.sh: error: element count must be a whole number, not '$n'" >&2; exit 2; }
done
for t in $THREADS; do
  [[ $t =~ ^[1-9][0-9]*$ ]] || { echo "cost_vs_size.sh: error: THREADS must be whole numbers, not '$t'" >&2; exit 2; }
done
[ -x "$BIN/icesim" ] || { echo "cost_vs_size.sh: error: no icesim in '$BIN' (make build)" >&2; exit 2; }
mkdir -p "$OUT"

for n in "${sizes[@]}"; do
  for t in $THREADS; do
    dir="$OUT/e$n-t$t"
    rm -rf "$dir" && mkdir -p "$dir"
    # (progress lines go to stderr; the last one has the steps/s of the stepping)
    rm -f "$OUT/e$n-t$t.log"
    if ! "$BIN/icesim" "$CASE" --set mesh.elements="$n" --until "$UNTIL" --threads "$t" -o "$dir/run.h5" \
      > "$dir/summary.txt" 2> "$dir/progress.txt"; then
      echo "cost_vs_size.sh: error: icesim failed (e$n, $t threads): $(tail -n 1 "$dir/progress.txt")" >&2
      rm -rf "$dir"
      exit 1
    fi
    { tail -n 1 "$dir/progress.txt"; cat "$dir/summary.txt"; } > "$OUT/e$n-t$t.log.tmp"
    mv "$OUT/e$n-t$t.log.tmp" "$OUT/e$n-t$t.log"
    rm -rf "$dir"
    echo "cost_vs_size.sh: e$n, $t threads: $(head -n 1 "$OUT/e$n-t$t.log")"
  done
done

python3 - "$OUT" "$UNTIL" "$THREADS" "${sizes[@]}" <<'EOF'
import math, re, sys
out, until, threads = sys.argv[1], float(sys.argv[2]), [int(t) for t in sys.argv[3].split()]
sizes = [int(s) for s in sys.argv[4:]]
rows, cost = [], {}
for n in sizes:
    for t in threads:
        path = f"{out}/e{n}-t{t}.log"
        text = open(path).read()
        rate, stages = re.search(r"([0-9.]+) steps/s", text), re.search(r"stage time: (.*)", text)
        if not rate or not stages or not float(rate.group(1)) > 0:
            sys.exit(f"cost_vs_size.sh: error: no steps/s or stage times in {path}")
        rate, stages = float(rate.group(1)), stages.group(1)
        ms = 1e3 / rate
        cost.setdefault(t, {})[n] = ms
        rows.append((n, t, rate, ms, 1e9 / (rate * n), stages))
with open(f"{out}/table.md", "w") as f:
    f.write(f"Saarinen case from t = 0 to {until:g} s, dt = 1e-4 s (icesim's steps/s over the stepping)\n\n")
    f.write("| elements | threads | steps/s | ms per step | wall ns per element-step | stage shares |\n|---:|---:|---:|---:|---:|---|\n")
    for n, t, rate, ms, ns, stages in rows:
        f.write(f"| {n} | {t} | {rate:.0f} | {ms:.3f} | {ns:.0f} | {stages} |\n")
    f.write("\n")
    for t, by_n in sorted(cost.items()):
        if len(by_n) < 2:
            continue
        xs = [math.log(n) for n in by_n]
        ys = [math.log(v) for v in by_n.values()]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        f.write(f"{t} thread(s): cost per step ~ elements^{p:.2f}\n\n")
print(open(f"{out}/table.md").read())
EOF
