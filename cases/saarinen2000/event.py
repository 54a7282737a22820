#!/usr/bin/env python3
"""The largest peak event of an ensemble run as pictures, in the style of the
paper's Figure 4 (ride-up, peak, bending failure, drop):

  event.py RESULTS RUN WORK BIN

The committed record (RESULTS/RUN/record.csv) gives the events (icefl, the
report's 1 Hz low-pass); the frames come from the stretches' run files on
this machine (WORK/RUN/stretch-K/run.h5[.partial], which are not committed).
Of the events whose frames (from 2 s before to 2 s after) one stretch's run
file holds, the one with the largest peak is rendered as a sequence by
icerender (interaction-zone camera, print size, F-L inset), and four of its
frames are copied into RESULTS/RUN/event/ with event.json (which event,
which frames, the commands, the commit): the report shows them. Standard
library only.
"""
import json
import os
import shutil
import subprocess
import sys

LOWPASS = 1.0  # Hz, as the report
BEFORE = AFTER = 2.0  # s of frames around the event
# The figure: four panels at print size (mm at dpi), the camera on the interaction zone.
RENDER = ["--camera", "interaction", "--size", "80x50mm", "--dpi", "300", "--inset", "--color", "damage"]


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
    best = None
    for e in events["events"]:
        for t0, t1, path in files:
            if e["start"]["time"] - BEFORE >= t0 and e["end"]["time"] + AFTER <= t1:
                if best is None or e["peak"]["F"] > best[0]["peak"]["F"]:
                    best = (e, path)
    if best is None:
        fail("none of %s's %d events lies within a run file kept here (%s)" % (
            run_name, len(events["events"]), ", ".join("%g-%g s" % (a, b) for a, b, _ in files)))
    event, path = best
    one = dict(events, events=[event])
    with open(os.path.join(tmp, "event.json"), "w") as f:
        json.dump(one, f, indent=1)
    frames = os.path.join(tmp, "frames")
    render = [os.path.join(bin_dir, "icerender"), path, "-o", frames, "--events", os.path.join(tmp, "event.json"),
              "--before", str(BEFORE), "--after", str(AFTER), "-q"] + RENDER
    run(render)
    drawn = load_json(os.path.join(frames, "render.json"))["frames"]
    times = [f["time"] for f in drawn]
    # Four moments: ride-up (the event's start), the peak, the failure (the
    # first frame after the peak where the filtered load is below half the peak:
    # the sheet has broken and its load is going) and the drop (the event's end).
    F = filtered_F(os.path.join(tmp, "fl.csv"))  # (as the events)
    peak_t, peak_F = event["peak"]["time"], event["peak"]["F"]
    failure_t = next((t for t, f in F if t > peak_t and f < 0.5 * peak_F), event["end"]["time"])
    moments = [("ride-up", event["start"]["time"]), ("peak", peak_t), ("failure", failure_t),
               ("drop", event["end"]["time"])]
    out = os.path.join(rdir, "event")
    staged = out + ".tmp"
    shutil.rmtree(staged, ignore_errors=True)
    os.makedirs(staged)
    panels = []
    for k, (label, t) in enumerate(moments):
        i = min(range(len(times)), key=lambda j: abs(times[j] - t))
        name = "%d_%s.png" % (k + 1, label)
        shutil.copy(os.path.join(frames, "frame_%05d.png" % i), os.path.join(staged, name))
        panels.append({"panel": name, "moment": label, "time_s": times[i], "wanted_time_s": t})
    commit = run([os.path.join(bin_dir, "icerender"), "--version"]).split("commit ")[-1].split()[0]
    meta = {"format": "ice-fdem-event-figure", "run": run_name, "event": event, "panels": panels,
            "run_file_stretch": os.path.basename(os.path.dirname(path)), "frames_rendered": len(times),
            "render_options": RENDER + ["--before", str(BEFORE), "--after", str(AFTER)], "icerender_commit": commit,
            "events_from": "icefl record.csv --lowpass %g --events" % LOWPASS}
    with open(os.path.join(staged, "event.json"), "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    shutil.rmtree(out, ignore_errors=True)
    os.replace(staged, out)
    print("event.py: %s: event %d (peak %.0f N at t = %.2f s, L = %.2f m) into %s" % (
        run_name, event["index"] + 1, peak_F, peak_t, event["peak"]["L"], out))


if __name__ == "__main__":
    main()
