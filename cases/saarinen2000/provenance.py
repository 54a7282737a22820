#!/usr/bin/env python3
"""The committed state of a validation-ensemble run (ensemble.sh):

  provenance.py count PROVENANCE.json      stretches recorded so far (0 if none)
  provenance.py reached PROVENANCE.json [UNTIL]
                                           "yes" if the run has reached UNTIL [s] (default: the case's end)
  provenance.py append R S RUN STATUS START END WALL THREADS COMMIT CASE [ICESIM OPTION...]

append adds stretch folder S to run folder R: S/fl.csv (icefl's record of the
stretch's run file) is appended to R/record.csv, S/run.ckpt.h5 replaces
R/run.ckpt.h5 (removed when the run is complete), and the stretch is added to
R/provenance.json, with the run's case file (relative to the repository when
in it) and --set options. Each file is written beside its final name and renamed.
Standard library only.
"""
import json
import os
import platform
import shutil
import sys


def fail(message):
    sys.exit("provenance: " + message)


def replace(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def read_provenance(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def count(path):
    p = read_provenance(path)
    print(0 if p is None else len(p["stretches"]))


def reached(path, until):
    p = read_provenance(path)
    if p is None or not p["stretches"]:
        print("no")
        return
    end = float(until) if until else p["resolved_case"]["time"]["duration"]
    print("yes" if p["t_end_s"] >= end * (1 - 1e-12) else "no")


def machine():
    cpu = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    memory = 0.0
    try:
        with open("/proc/meminfo") as f:
            memory = int(f.readline().split()[1]) / 2**20
    except (OSError, ValueError, IndexError):
        pass
    return {"hostname": platform.node(), "cpu": cpu, "cores": os.cpu_count(), "memory_GiB": round(memory, 1),
            "os": platform.platform()}


def resolved_case(check_path):
    """The resolved case JSON at the top of `icesim --check`'s report."""
    with open(check_path) as f:
        text = f.read()
    try:
        case, _ = json.JSONDecoder().raw_decode(text)
    except ValueError:
        fail(check_path + " does not start with the resolved case (icesim --check)")
    return case


def read_record(path):
    with open(path) as f:
        lines = f.read().splitlines()
    if not lines:
        fail(path + " is empty")
    return lines[0], lines[1:]


def case_file(path):
    repository = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    relative = os.path.relpath(os.path.abspath(path), repository)
    return path if relative.startswith("..") else relative


def sets(options):
    """The values of --set KEY=VALUE and --set=KEY=VALUE in icesim's options."""
    found = []
    for k, o in enumerate(options):
        if o == "--set" and k + 1 < len(options):
            found.append(options[k + 1])
        elif o.startswith("--set="):
            found.append(o[len("--set="):])
    return found


# Case keys added to icesim after runs of the ensemble began, each with the
# value that gives the code's behaviour from before it: a stretch by newer
# code resolves the key, the run's first stretches did not, and at that value
# both are the same run.
ADDED_KEYS = {("contact", "overlap_refresh_steps"): 1}


def same_case(recorded, case):
    """The resolved cases are equal, but for ADDED_KEYS that one lacks and the other has at its old value."""
    def without_added(c):
        c = json.loads(json.dumps(c))
        for (section, key), old in ADDED_KEYS.items():
            if section in c and c[section].get(key, old) == old:
                c[section].pop(key, None)
        return c
    return without_added(recorded) == without_added(case)


def append(R, S, run, status, start, end, wall, threads, commit, case_path, *options):
    prov_path = os.path.join(R, "provenance.json")
    prov = read_provenance(prov_path)
    case = resolved_case(os.path.join(S, "check.txt"))
    if prov is None:
        prov = {"format": "ice-fdem-ensemble-run", "run": run, "elements": case["mesh"]["elements"],
                "seed": case["mesh"]["seed"], "case_file": case_file(case_path), "sets": sets(list(options)),
                "dt_s": case["time"]["dt"], "resolved_case": case, "status": "running", "stretches": []}
    elif not same_case(prov["resolved_case"], case):
        fail("the stretch's resolved case differs from provenance.json's: not the same run")

    header, rows = read_record(os.path.join(S, "fl.csv"))
    if not rows:
        fail(S + "/fl.csv has no samples: the stretch simulated less than one load interval")
    record = os.path.join(R, "record.csv")
    if os.path.exists(record):
        old_header, old_rows = read_record(record)
        if old_header != header:
            fail("the stretch's columns (" + header + ") differ from record.csv's (" + old_header + ")")
        last = float(old_rows[-1].split(",")[0]) if old_rows else -1.0
        if float(rows[0].split(",")[0]) <= last:
            fail("the stretch starts at t = " + rows[0].split(",")[0] + " s, not after record.csv's last sample")
        rows = old_rows + rows
    t_begin = prov["stretches"][-1]["t_end_s"] if prov["stretches"] else 0.0
    t_end = float(rows[-1].split(",")[0])

    # A run stopped by UNTIL before the case's end is paused, not complete.
    if status == "complete" and t_end < case["time"]["duration"] * (1 - 1e-12):
        status = "paused"
    ckpt = os.path.join(R, "run.ckpt.h5")
    stretch = {
        "index": len(prov["stretches"]), "status": status,
        "commit": commit.removesuffix("+changes"),
        "uncommitted_changes": commit.endswith("+changes"),
        "t_start_s": t_begin, "t_end_s": t_end,
        "steps": round((t_end - t_begin) / prov["dt_s"]),
        "wall_s": int(wall), "threads": int(threads) or os.cpu_count(),
        "started_utc": start, "ended_utc": end, "machine": machine(),
    }
    stretch["steps_per_s"] = round(stretch["steps"] / max(1, stretch["wall_s"]), 1)

    replace(record, header + "\n" + "\n".join(rows) + "\n")
    if status == "complete":
        if os.path.exists(ckpt):
            os.remove(ckpt)
    else:
        shutil.copyfile(os.path.join(S, "run.ckpt.h5"), ckpt + ".tmp")
        os.replace(ckpt + ".tmp", ckpt)
        stretch["checkpoint_bytes"] = os.path.getsize(ckpt)
    prov["stretches"].append(stretch)
    prov["status"] = status if status == "complete" else "running"
    prov["t_end_s"] = t_end
    prov["wall_s"] = sum(s["wall_s"] for s in prov["stretches"])
    replace(prov_path, json.dumps(prov, indent=2) + "\n")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "count":
        count(sys.argv[2])
    elif len(sys.argv) in (3, 4) and sys.argv[1] == "reached":
        reached(sys.argv[2], sys.argv[3] if len(sys.argv) == 4 else "")
    elif len(sys.argv) >= 12 and sys.argv[1] == "append":
        append(*sys.argv[2:])
    else:
        fail("usage: provenance.py count PROVENANCE.json | reached PROVENANCE.json [UNTIL] | append R S RUN STATUS START END WALL THREADS COMMIT CASE [ICESIM OPTION...]")
