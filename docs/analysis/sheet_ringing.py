#!/usr/bin/env python3
# The ringing of the intact sheet after a step edge load (docs/theory.md,
# "Beams", "Measured: the intact sheet rings"), from a run of
# docs/analysis/sheet_ringing.json:
#   build/release/bin/icesim docs/analysis/sheet_ringing.json -o ring/run.h5
#   python3 docs/analysis/sheet_ringing.py ring/run.h5      (needs h5py, numpy)
# Prints the successive extrema of the loaded edge's mean deflection about
# its mean over the last second, the damping ratio from the logarithmic
# decrement of successive maxima, and half the peak-to-peak as a share of
# the static deflection around t = 1..5 s.
import sys
import h5py
import numpy as np

f = h5py.File(sys.argv[1], "r")
t = f["/frames/time"][:]
pos = f["/frames/position"][:]
edge = np.where(pos[0][:, 0] < 0.25)[0]
z = pos[:, edge, 2].mean(axis=1) - pos[0][edge, 2].mean()
dev = z - z[t > t[-1] - 1.0].mean()
static = abs(z[t > t[-1] - 1.0].mean())
ext = [(t[i], dev[i]) for i in range(1, len(dev) - 1) if (dev[i] - dev[i - 1]) * (dev[i + 1] - dev[i]) < 0]
print("static edge deflection %.2f mm" % (1e3 * static))
maxima = [e for e in ext if e[1] > 0]
for (t0, a0), (t1, a1) in zip(maxima, maxima[1:6]):
    d = np.log(a0 / a1)
    print("maxima at %.3f and %.3f s: period %.3f s, zeta %.4f" % (t0, t1, t1 - t0, d / np.sqrt(4 * np.pi ** 2 + d * d)))
for tc in (1, 2, 3, 4, 5):
    sel = (t > tc - 0.5) & (t < tc + 0.5)
    half = (dev[sel].max() - dev[sel].min()) / 2
    print("t = %d s: half peak-to-peak %.2f mm, %.0f %% of the static deflection" % (tc, 1e3 * half, 100 * half / static))
