#!/usr/bin/env bash
# The `make demo` driver: bash cases/demo/run.sh BIN_DIR OUT_DIR
# Builds a coarse mesh of the Saarinen (2000) sheet and runs a short, coarse
# version of cases/saarinen2000/case.json (DEMO_UNTIL seconds of simulated
# time, default 2 s; a few minutes of wall time at most), then prints where
# the output went. Later steps (F-L analysis, rendering) append below.
set -euo pipefail

BIN=${1:?usage: run.sh BIN_DIR OUT_DIR}
OUT=${2:?usage: run.sh BIN_DIR OUT_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
CASE="$HERE/../saarinen2000/case.json"
UNTIL=${DEMO_UNTIL:-2}
THREADS=${DEMO_THREADS:-1}   # 0: all cores (1 is more predictable on a busy machine)

mkdir -p "$OUT"
for tool in icemesh icesim; do
  [ -x "$BIN/$tool" ] || { echo "demo: $BIN/$tool is missing; build first (make build)" >&2; exit 1; }
done

# 1. Mesh: the paper's coarsest tessellation (1 422 elements, l = 5.3 h).
echo "demo: meshing the 4.6 m x 17.5 m sheet (1422 elements)"
"$BIN/icemesh" rect --width 4.6 --length 17.5 --thickness 0.045 --elements 1422 --seed 1 -o "$OUT/mesh.h5" >/dev/null

# 2. Simulation: the Saarinen case for the first $UNTIL s, with frames every
#    0.1 s for a smooth animation.
echo "demo: running icesim to t = $UNTIL s"
"$BIN/icesim" "$CASE" --mesh "$OUT/mesh.h5" -o "$OUT/run.h5" --until "$UNTIL" --threads "$THREADS" \
  --set output.frame_interval=0.1

# 3. F-L record (icefl): CSV, statistics (printed and fl.stats.json), events, plot.
[ -x "$BIN/icefl" ] || { echo "demo: $BIN/icefl is missing; build first (make build)" >&2; exit 1; }
echo "demo: F-L record"
"$BIN/icefl" "$OUT/run.h5" -o "$OUT/fl.csv" --stats --events --plot "$OUT/fl.png"

# 4. Pictures (icerender): the last frame, and a short sequence with the F-L
#    inset (+ MP4 when ffmpeg exists). --force: make demo rewrites run.h5.
[ -x "$BIN/icerender" ] || { echo "demo: $BIN/icerender is missing; build first (make build)" >&2; exit 1; }
echo "demo: rendering the last frame and a sequence (icerender)"
"$BIN/icerender" "$OUT/run.h5" -o "$OUT/last.png" --camera iso --color damage --force -q
VIDEO=(); command -v ffmpeg >/dev/null && VIDEO=(--video "$OUT/frames.mp4")
"$BIN/icerender" "$OUT/run.h5" -o "$OUT/frames" --every 0.25 --camera edge --color damage --inset --force -q "${VIDEO[@]}"

echo "demo: output in $OUT/"
echo "  mesh.h5 / mesh.xdmf   the sheet mesh"
echo "  run.h5                frames, loads, energies (docs/file-formats.md; h5py, icefl, icerender)"
echo "  run.xdmf              open in ParaView: bodies, beams (damage), centroids over time"
echo "  fl.csv / fl.png       F-L record and plot; fl.stats.json, fl.events.csv/.json (icefl)"
echo "  last.png, frames/     icerender pictures (frames/render.json: the spec used), frames.mp4"
echo "  run.ckpt.h5           checkpoint: continue with  $BIN/icesim --resume $OUT/run.ckpt.h5 --until 20"
