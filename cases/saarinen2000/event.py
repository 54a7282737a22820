#!/usr/bin/env python3
"""The largest peak event of an ensemble run as pictures, in the style of the
paper's Figure 4 (ride-up, peak, bending failure, drop):

  event.py RESULTS RUN WORK BIN

The committed record (RESULTS/RUN/record.csv) gives the events (icefl, the
report's 1 Hz low-pass); the frames come from the stretches' run files on
this machine (WORK/RUN/stretch-K/run.h5[.partial], which are not committed).
Each event has four moments (moments()); of the events whose moments the
kept run files hold, the one with the largest peak is drawn by icerender at
each moment (the stored frame nearest to it; interaction camera, print
size, the whole run's F-L record as the inset) into RESULTS/RUN/event/,
with event.json (which event, the moments, the options, the commit): the
report shows them. Standard library only.
"""
import json
import os
import shutil
import subprocess
import sys

LOWPASS = 1.0  # Hz, as the report
FRAME = 0.5  # s between the run files' frames (the case's output.frame_interval): a panel shows the nearest
# The figure: four panels at print size (mm at dpi), the camera on the interaction zone.
RENDER = ["--camera", "interaction", "--size", "80x50mm", "--dpi", "300", "--font-size", "7", "--inset",
          "--color", "damage"]


def fail(message):
    sys.exit("event.py: " + message)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, HDF5_USE_FILE_LOCKING="FALSE"))
    if r.returncode != 0:
        fail(" ".join(cmd) + ": " + (r.stderr.strip() or r.stdout.strip()))
    return r.stdout


def load_json(path):
    with open(path) as f:
        return json.load(f)


def stretch_files(work, run_name, prov):
    """(t_start, t_end, run file) of each stretch whose run file is here."""
    found = []
    for s in prov.get("stretches", []):
        d = os.path.join(work, run_name, "stretch-%d" % s["index"])
        for name in ("run.h5", "run.h5.partial"):
            p = os.path.join(d, name)
            if os.path.exists(p):
                found.append((s["t_start_s"], s["t_end_s"], p))
                break
    return found


def filtered_F(record):
    """(time, low-passed F [N]) of icefl's CSV."""
    with open(record) as f:
        head = f.readline().strip().split(",")
        it, iF = head.index("time_s"), head.index("F_lowpass_N")
        return [(float(r[it]), float(r[iF])) for r in (line.strip().split(",") for line in f) if r and r[0]]


def moments(event, F):
    """The four moments of an event [s]: ride-up (the load rising through
    half its peak, the last time before the peak), the peak, the failure
    (the load falling below half the peak, the first time after it) and
    the drop (the event's end, the trough before the next event)."""
    peak_t, half = event["peak"]["time"], 0.5 * event["peak"]["F"]
    start, end = event["start"]["time"], event["end"]["time"]
    rise = [t for t, f in F if start <= t < peak_t and f < half]
    fall = [t for t, f in F if peak_t < t <= end and f < half]
    return [("ride-up", rise[-1] if rise else start), ("peak", peak_t), ("failure", fall[0] if fall else end),
            ("drop", end)]


def main():
    if len(sys.argv) != 5:
        fail("usage: event.py RESULTS RUN WORK BIN")
    results, run_name, work, bin_dir = sys.argv[1:]
    rdir = os.path.join(results, run_name)
    prov = load_json(os.path.join(rdir, "provenance.json"))
    width = prov["resolved_case"]["structures"][0]["width"]
    files = stretch_files(work, run_name, prov)
    if not files:
        fail("no run file of %s's stretches in %s (frames are kept only on the machine that ran them)" %
             (run_name, os.path.join(work, run_name)))
    tmp = os.path.join(work, run_name, "event")
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    icefl = os.path.join(bin_dir, "icefl")
    run([icefl, os.path.join(rdir, "record.csv"), "--width", str(width), "--structure", "plane", "--lowpass",
         str(LOWPASS), "--events", "-o", os.path.join(tmp, "fl.csv")])
    events = load_json(os.path.join(tmp, "fl.events.json"))
    F = filtered_F(os.path.join(tmp, "fl.csv"))  # (as the events)
    def holder(t):  # the kept run file with frames at t
        return next((path for a, b, path in files if a + 0.5 * FRAME <= t <= b - 0.5 * FRAME), None)

    best = None
    for e in events["events"]:
        m = moments(e, F)
        if all(holder(t) for _, t in m) and (best is None or e["peak"]["F"] > best[0]["peak"]["F"]):
            best = (e, m)
    if best is None:
        fail("none of %s's %d events has its moments within the run files kept here (%s)" % (
            run_name, len(events["events"]), ", ".join("%g-%g s" % (a, b) for a, b, _ in files)))
    event, chosen = best
    out = os.path.join(rdir, "event")
    staged = out + ".tmp"
    shutil.rmtree(staged, ignore_errors=True)
    os.makedirs(staged)
    panels = []
    for k, (label, t) in enumerate(chosen):
        name = "%d_%s.png" % (k + 1, label)
        path = holder(t)
        run([os.path.join(bin_dir, "icerender"), path, "-o", os.path.join(staged, name), "--time", "%.3f" % t,
             "-q", "--inset-record", os.path.join(rdir, "record.csv")] + RENDER)
        panels.append({"panel": name, "moment": label, "time_s": t,
                       "run_file": os.path.relpath(path, os.path.join(work, run_name))})
    commit = run([os.path.join(bin_dir, "icerender"), "--version"]).split("commit ")[-1].split()[0]
    meta = {"format": "ice-fdem-event-figure", "run": run_name, "event": event, "panels": panels,
            "render_options": RENDER + ["--inset-record", "record.csv"], "frame_interval_s": FRAME,
            "icerender_commit": commit,
            "events_from": "icefl record.csv --lowpass %g --events" % LOWPASS}
    with open(os.path.join(staged, "event.json"), "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    shutil.rmtree(out, ignore_errors=True)
    os.replace(staged, out)
    print("event.py: %s: event %d (peak %.0f N at t = %.2f s, L = %.2f m) into %s" % (
        run_name, event["index"] + 1, event["peak"]["F"], event["peak"]["time"], event["peak"]["L"], out))


if __name__ == "__main__":
    main()
