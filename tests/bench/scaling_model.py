#!/usr/bin/env python3
"""The speed-up model of docs/scaling.md from bench_halo's counts.

    python3 tests/bench/scaling_model.py COARSE|FINE HALO.json [...]

HALO.json is bench_halo's output for one checkpoint. COARSE uses the unit
costs of the 1 422-element validation case (docs/performance.md, "The real
case (session 8)"), FINE those of the intact 36 709-element sheet (same
file, "Time step", session 3). Prints one markdown table per file: the
step time and speed-up on R ranks for each interconnect.
"""
import json
import math
import sys

# One core's cost per step of each kind of work [microseconds per item].
UNIT_COSTS = {
    # Session 8, t = 64 s, L = 3.2 m: 2.64 ms per step, shares contact 60 %,
    # beams 13 %, water 9 %, contact_damping 9 %, integrate 3 %, gather 2 %,
    # record 2 %, the rest (broad phase, drive, cohesive, gravity) 2 %;
    # 2 278 live candidates, 777 touching pairs, 3 345 intact beams, 1 422
    # moving bodies.
    "COARSE": {
        "live": 0.60 * 2640 / 2278,            # narrow phase per live candidate
        "touching": (0.09 + 0.02) * 2640 / 777,  # damping + gather per touching pair
        "beam": 0.13 * 2640 / 3345,            # beams (and cohesive links) per intact beam
        "body": (0.09 + 0.03 + 0.02) * 2640 / 1422,  # water, integrate, the rest per moving body
        "record": 0.02 * 2640,                 # per step, whole
    },
    # Session 3, 1 thread, contact on, no touching pairs (ms per step): beams
    # 13.4, water 6.5, record 2.2, integrate 2.0, gather 1.4, contact 1.3,
    # broad phase 0.39, drive 0.3, gravity 0.27; 109 198 beams, 36 709 bodies.
    "FINE": {
        "live": 0.0,
        "touching": 0.0,
        "beam": 13.4e3 / 109198,
        "body": (6.5 + 2.0 + 1.4 + 1.3 + 0.39 + 0.3 + 0.27) * 1e3 / 36709,
        "record": 2.2e3,
    },
}

# Interconnects: latency of one message [us] and bandwidth [bytes/us]
# (typical OSU micro-benchmark figures for OpenMPI 4 on each).
NETWORKS = [
    ("one node (shared memory)", 0.5, 5000.0),
    ("InfiniBand EDR (UCX)", 1.5, 10000.0),
    ("10 Gb Ethernet (TCP)", 30.0, 1100.0),
]
NEIGHBOUR_ROUNDS = 4  # halo state, provisional forces, mid velocities, final forces


def model(scene, r, cost, alpha, beta, record_splits):
    """Step time [us] on r ranks: the busiest rank's work, the unsplit part,
    the exchanges with the neighbours and one allreduce (the rebuild flag
    and the exact load and energy sums)."""
    share = r["largest_share"]
    work = (cost["live"] * scene["live"] * share["live"] + cost["touching"] * scene["touching"] * share["touching"] +
            cost["beam"] * scene["intact_beams"] * share["beams"] + cost["body"] * scene["moving"] * share["bodies"])
    serial = cost["record"] * (share["bodies"] if record_splits else 1.0)
    sent = r["per_rank_mean_max"]["bytes_sent"][1]
    comm = NEIGHBOUR_ROUNDS * alpha + sent / beta + alpha * math.ceil(math.log2(r["R"]))
    return work + serial + comm, work, serial, comm


def main():
    cost = UNIT_COSTS[sys.argv[1]]
    for path in sys.argv[2:]:
        lines = [json.loads(l) for l in open(path) if l.strip()]
        scene, runs = lines[0], lines[1:]
        one = (cost["live"] * scene["live"] + cost["touching"] * scene["touching"] +
               cost["beam"] * scene["intact_beams"] + cost["body"] * scene["moving"] + cost["record"])
        print("%s (t = %.1f s, L = %.2f m): one core %.2f ms/step\n" % (scene["checkpoint"], scene["t_s"], scene["L_m"],
                                                                       one / 1e3))
        print("| R | busiest rank's work [ms] | record [ms] | sent per rank [kB] | "
              + " | ".join("%s: ms/step, speed-up" % n for n, _, _ in NETWORKS) + " | speed-up, record split (IB) |")
        print("|---|---|---|---|" + "---|" * len(NETWORKS) + "---|")
        for r in runs:
            cells = []
            for name, alpha, beta in NETWORKS:
                t, work, serial, comm = model(scene, r, cost, alpha, beta, False)
                cells.append("%.3f, %.1f" % (t / 1e3, one / t))
            t_split = model(scene, r, cost, NETWORKS[1][1], NETWORKS[1][2], True)[0]
            note = " (second neighbours: %d pairs)" % r["beyond_neighbour"] if r["beyond_neighbour"] else ""
            print("| %d%s | %.3f | %.3f | %.1f | %s | %.1f |" % (
                r["R"], note, model(scene, r, cost, 0, 1, False)[1] / 1e3, cost["record"] / 1e3,
                r["per_rank_mean_max"]["bytes_sent"][1] / 1e3, " | ".join(cells), one / t_split))
        print()


main()
