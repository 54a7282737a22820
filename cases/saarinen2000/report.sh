#!/usr/bin/env bash
# Writes the validation report (markdown) to stdout, from the outputs the
# Makefile next to this script made:  report.sh OUT LOWPASS RUN_DIR...
# Each RUN_DIR is OUT/e<elements>_s<seed> with fl.stats.json (low-pass),
# fl_raw.stats.json, fl.png and max_load.png; OUT has envelope.csv,
# envelope.runs.csv and envelope.png. Paper values: docs/theory.md, "The validation case".
set -euo pipefail

OUT=${1:?usage: report.sh OUT LOWPASS RUN_DIR...}
LOWPASS=${2:?usage: report.sh OUT LOWPASS RUN_DIR...}
shift 2
[ $# -gt 0 ] || { echo "report.sh: no runs given" >&2; exit 1; }
PAPER=1.05   # kN/m: the paper's mean over nine runs of the maximum line load
PAPER_2D=1.15

# The number after "key": in a flat JSON file (icefl's stats).
value() {
  local v
  v=$(sed -n "s/.*\"$2\": *\"*\([^\",]*\)\"*,*\$/\1/p" "$1" | head -n 1)
  [ -n "$v" ] || { echo "report.sh: $1 has no \"$2\"" >&2; exit 1; }
  echo "$v"
}

rel() { basename "$1"; }

echo "# Validation report: Saarinen (2000) inclined plane"
echo
echo "Made by \`make validation\` (cases/saarinen2000/Makefile) on $(date -u +%Y-%m-%d) UTC"
if command -v git >/dev/null && git -C "$(dirname "$0")" rev-parse --short HEAD >/dev/null 2>&1; then
  echo "at commit $(git -C "$(dirname "$0")" rev-parse --short HEAD)."
else
  echo "(commit unknown)."
fi
echo "Line loads are F / 4.6 m; \"filtered\" is a zero-phase ${LOWPASS} Hz low-pass (icefl --lowpass)."
echo
echo "## Runs"
echo
echo "| run | elements | seed | L reached [m] | max line load, filtered [kN/m] | max, unfiltered [kN/m] | mean [kN/m] | peak events | peak trend [N/m] | r(F, weight on plane) |"
echo "|---|---|---|---|---|---|---|---|---|---|"
rows=""
for dir in "$@"; do
  name=$(rel "$dir")
  n=${name%_s*}; n=${n#e}; s=${name##*_s}
  f="$dir/fl.stats.json"; r="$dir/fl_raw.stats.json"
  max=$(value "$f" max_line_load_kN_per_m); raw=$(value "$r" max_line_load_kN_per_m)
  mean=$(value "$f" mean_line_load_kN_per_m); ev=$(value "$f" events)
  trend=$(value "$f" peak_trend_slope_N_per_m); corr=$(value "$f" weight_correlation)
  lend=$(value "$f" L_end_m)
  awk -v name="$name" -v n="$n" -v s="$s" -v l="$lend" -v mx="$max" -v raw="$raw" -v mean="$mean" -v ev="$ev" \
      -v tr="$trend" -v c="$corr" 'BEGIN {
        printf "| [%s](%s/fl.png) | %d | %d | %.2f | %.3f | %.3f | %.3f | %d | %+.0f | %.2f |\n", name, name, n, s, l, mx, raw, mean, ev, tr, c }'
  rows+="$n $max $raw $mean $lend"$'\n'
done
echo
echo "## Against the paper"
echo
printf '%s' "$rows" | awk -v paper="$PAPER" -v p2d="$PAPER_2D" '
  NF == 5 { k++; mx += $2; raw += $3; mean += $4; lmin = (k == 1 || $5 < lmin) ? $5 : lmin
            size[$1] += $2; count[$1]++ }
  END {
    mx /= k; raw /= k; mean /= k
    printf "- Mean over the %d runs of the maximum line load: **%.3f kN/m** filtered (%+.0f %% against the paper'"'"'s %.2f kN/m), %.3f kN/m unfiltered (%+.0f %%); the paper'"'"'s 2D model gave %.2f kN/m.\n", k, mx, 100 * (mx / paper - 1), paper, raw, 100 * (raw / paper - 1), p2d
    printf "- Mean line load over the runs: %.3f kN/m.\n", mean
    m = 0
    for (n in size) keys[++m] = n + 0
    for (i = 2; i <= m; i++)  # (sorted by element count)
      for (j = i; j > 1 && keys[j] < keys[j - 1]; j--) { t = keys[j]; keys[j] = keys[j - 1]; keys[j - 1] = t }
    printf "- By element count (the paper found no trend with element size):"
    for (i = 1; i <= m; i++) printf "%s %d elements %.3f kN/m (%d runs)", (i > 1 ? ";" : ""), keys[i], size[keys[i]] / count[keys[i]], count[keys[i]]
    printf ".\n"
    if (lmin < 16.4) printf "- **Not the whole case:** the shortest run reached L = %.2f m of 16.5 m, so these are the maxima so far.\n", lmin
  }'
echo
echo "## Pictures"
echo
echo "Envelope of F over the runs (icefl envelope, filtered): ![envelope](envelope.png)"
echo
for dir in "$@"; do
  name=$(rel "$dir")
  t=$(value "$dir/fl.stats.json" max_F_time_s)
  printf -- '- %s, side view at the largest load (t = %.2f s): ![%s](%s/max_load.png)\n' "$name" "$t" "$name" "$name"
done
