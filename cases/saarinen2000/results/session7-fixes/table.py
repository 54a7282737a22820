#!/usr/bin/env python3
# The table of docs/validation-history.md ("Status (2026-12-17, session 7)") from the
# committed records:  python3 table.py [L_cut, default 3]
# Needs numpy. Max and mean of the 1 Hz low-passed F for L <= L_cut (line load
# = F / 4.6 m), peak events of icefl --events peaking at L <= L_cut, Pearson r
# and least-squares line of the low-passed F against the weight of ice on
# the plane (all samples of the record, as in the table).
import csv, gzip, os, sys
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
L_CUT = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0
WIDTH = 4.6
RUNS = [("before (dfbbebf)", "base"), ("+ crack closure", "crack"),
        ("+ dashpots at the mid-step velocity", "no_tdamp"), ("+ tangential dashpot (all)", "all")]

def read(name):
    with gzip.open(os.path.join(HERE, name), "rt") as f:
        return list(csv.DictReader(f))

print("| to L = %g m | max line load | at L | mean | peak events | r(F, W) | fit F = a W + b |" % L_CUT)
print("|---|---|---|---|---|---|---|")
for label, run in RUNS:
    fl = read("fl_%s.csv.gz" % run)
    L = np.array([float(r["L_m"]) for r in fl])
    F = np.array([float(r["F_lowpass_N"]) for r in fl])
    W = np.array([float(r["supported_weight_N"]) for r in read("weight_%s.csv.gz" % run)])
    events = sum(float(r["peak_L_m"]) <= L_CUT for r in read("events_%s.csv.gz" % run))
    cut = L <= L_CUT
    i = np.argmax(F[cut])
    n = min(len(F), len(W))
    a, b = np.polyfit(W[:n], F[:n], 1)
    r = np.corrcoef(F[:n], W[:n])[0, 1]
    print("| %s | %.3f kN/m | %.2f m | %.3f kN/m | %d | %.2f | %.2f W + %.0f N |" %
          (label, F[cut][i] / WIDTH / 1e3, L[cut][i], F[cut].mean() / WIDTH / 1e3, events, r, a, b))
