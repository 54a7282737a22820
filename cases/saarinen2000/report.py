#!/usr/bin/env python3
"""The validation report from the committed ensemble runs, with no simulation:

  report.py RESULTS OUT BIN [DISCUSSION]

RESULTS holds one folder per run, e<elements>-s<seed>/, with record.csv and
provenance.json (ensemble.sh). OUT gets validation.md and validation.html,
with the figures and icefl's outputs in OUT/validation/ (the same layout as
docs/, so the report's links work in both places). BIN holds icefl.
DISCUSSION (optional) is a hand-written markdown file appended as the
report's last section. The report is the same bytes for the same results,
except its "Generated" line. Standard library only.
"""
import html
import json
import math
import os
import re
import shutil
import subprocess
import sys
from datetime import datetime, timezone

PAPER = 1.05      # kN/m: the paper's mean over nine runs of the maximum line load
PAPER_BAND = 0.25  # the paper's runs were within 25 % of the experiment
PAPER_2D = 1.15   # kN/m: the 2D model of Paavilainen et al. (2009)
LOWPASS = 1.0     # Hz: the cutoff the maxima are taken after


def fail(message):
    sys.exit("report.py: " + message)


def icefl(bin_dir, *args):
    r = subprocess.run([os.path.join(bin_dir, "icefl"), *args], capture_output=True, text=True)
    if r.returncode != 0:
        fail("icefl " + " ".join(args) + ": " + r.stderr.strip())


def load_json(path):
    with open(path) as f:
        return json.load(f)


def croasdale(case, ride_up_height):
    """The two Croasdale (ISO 19906) terms for a plane [N/m]: breaking, and
    ride-up for the ice on the slope (length ride_up_height / sin a)."""
    ice, plane = case["ice"], case["structures"][0]
    a = math.radians(plane["angle_deg"])
    mu = case["contact"]["friction_ice_structure"]
    xi = (math.sin(a) + mu * math.cos(a)) / (math.cos(a) - mu * math.sin(a))
    h, rho_i, g = ice["thickness"], ice["density"], case["gravity"]
    rho_w, E = case["water"]["density"], case["beams"]["youngs_modulus"]
    breaking = 0.68 * xi * case["beams"]["tensile_strength"] * (rho_w * g * h**5 / E) ** 0.25
    ride_up_per_m = rho_i * g * h * xi
    return breaking, ride_up_per_m * ride_up_height / math.sin(a), ride_up_per_m


def runs_in(results):
    found = []
    for name in sorted(os.listdir(results)):
        m = re.fullmatch(r"e(\d+)-s(\d+)", name)
        d = os.path.join(results, name)
        if m and os.path.exists(os.path.join(d, "record.csv")) and os.path.exists(os.path.join(d, "provenance.json")):
            found.append((int(m.group(1)), int(m.group(2)), name, d))
    if not found:
        fail("no runs (e<elements>-s<seed>/ with record.csv and provenance.json) in " + results)
    return sorted(found)


def analyse(results, out, bin_dir):
    rows = []
    width = None
    for elements, seed, name, d in runs_in(results):
        prov = load_json(os.path.join(d, "provenance.json"))
        case = prov["resolved_case"]
        w = case["structures"][0]["width"]
        if width is not None and w != width:
            fail(name + ": the plane is " + str(w) + " m wide, the other runs' " + str(width) + " m")
        width = w
        o = os.path.join(out, "validation", name)
        os.makedirs(o, exist_ok=True)
        record = os.path.join(d, "record.csv")
        icefl(bin_dir, record, "--width", str(w), "--structure", "plane", "-o", os.path.join(o, "fl.csv"), "--stats",
              "--events", "--lowpass", str(LOWPASS), "--plot", os.path.join(o, "fl.png"))
        icefl(bin_dir, record, "--width", str(w), "--structure", "plane", "-o", os.path.join(o, "fl_raw.csv"), "--stats")
        st = load_json(os.path.join(o, "fl.stats.json"))
        raw = load_json(os.path.join(o, "fl_raw.stats.json"))
        event_json = os.path.join(d, "event", "event.json")  # event.py's pictures
        event = load_json(event_json) if os.path.exists(event_json) else None
        rows.append({"name": name, "elements": elements, "seed": seed, "prov": prov, "case": case, "stats": st,
                     "raw": raw, "records": record, "event": event, "dir": d,
                     "filtered_csv": os.path.join(o, "fl.csv")})
    icefl(bin_dir, "envelope", *[r["records"] for r in rows], "--width", str(width), "--structure", "plane",
          "--lowpass", str(LOWPASS), "-o", os.path.join(out, "validation", "envelope.csv"),
          "--plot", os.path.join(out, "validation", "envelope.png"))
    return rows


def time_left(prov, duration):
    """' (last stretch: N steps/s on T threads, about H h (or M min) more at that rate)'
    for an unfinished run, from its provenance; '' when it has no timed stretch."""
    timed = [st for st in prov["stretches"] if st.get("steps_per_s")]
    if not timed:
        return ""
    last = timed[-1]
    seconds = (duration - prov["t_end_s"]) / prov["dt_s"] / last["steps_per_s"]
    left = "%.1f h" % (seconds / 3600.0) if seconds >= 3600.0 else "%.0f min" % (seconds / 60.0)
    return " (last stretch: %.0f steps/s on %d thread%s, about %s more at that rate)" % (
        last["steps_per_s"], last["threads"], "" if last["threads"] == 1 else "s", left)


def max_line_load_to(row, L_max):
    """The run's largest filtered line load [kN/m] over L <= L_max, from
    icefl's filtered record (analyse())."""
    width = row["case"]["structures"][0]["width"]
    with open(row["filtered_csv"]) as f:
        head = f.readline().strip().split(",")
        iL, iF = head.index("L_m"), head.index("F_lowpass_N")
        F = [float(r[iF]) for r in (line.strip().split(",") for line in f) if r and r[0] and float(r[iL]) <= L_max]
    return max(F) / width / 1e3


def f3(v):
    return "n/a" if v is None else "%.3f" % v


def shown_event(rows):
    """The row whose rendered event (event.py) the report shows: the largest."""
    with_event = [r for r in rows if r["event"]]
    return max(with_event, key=lambda r: r["event"]["event"]["peak"]["F"]) if with_event else None


def copy_event(row, out):
    o = os.path.join(out, "validation", row["name"], "event")
    os.makedirs(o, exist_ok=True)
    for p in row["event"]["panels"]:
        shutil.copy(os.path.join(row["dir"], "event", p["panel"]), os.path.join(o, p["panel"]))


def report_markdown(rows, discussion):
    duration = rows[0]["case"]["time"]["duration"]
    speed = rows[0]["case"]["drive"]["speed"]
    L_full = duration * speed
    md = []
    md.append("# Validation: the Saarinen (2000) inclined-plane case")
    md.append("")
    md.append("Generated by `make validation-report` from the runs committed in cases/saarinen2000/results/ "
              "on %s." % datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"))
    md.append("Do not edit: change the runs, cases/saarinen2000/report.py or cases/saarinen2000/discussion.md, "
              "and run `make validation-report DOCS=1`.")
    md.append("")
    md.append("The case (docs/theory.md, \"The validation case\"): a floating 0.045 m sheet pushed at %g m/s into a "
              "50° plane for %g s (L = %g m). Line loads are F / %g m; *filtered* is icefl's zero-phase %g Hz "
              "low-pass. The paper does not say how its record was filtered; the filter keeps one-sample "
              "contact spikes from setting the maxima, and the unfiltered maxima are given beside them." %
              (speed, duration, L_full, rows[0]["case"]["structures"][0]["width"], LOWPASS))
    md.append("")
    md.append("## Runs")
    md.append("")
    md.append("| run | elements | seed | state | L reached [m] | max line load, filtered [kN/m] | max, unfiltered [kN/m] "
              "| mean line load [kN/m] | peak events | peak trend [N/m per m of L] | r(F, weight on plane) "
              "| max ride-up: height / slope length [m] | Croasdale at that ride-up [kN/m] | wall time [h] | stretches, commits |")
    md.append("|" + "---|" * 15)
    for r in rows:
        st, raw, prov, case = r["stats"], r["raw"], r["prov"], r["case"]
        L = st["L_end_m"]
        state = "complete" if prov["status"] == "complete" else "running"
        H = st.get("max_ride_up_height_m")
        angle = math.radians(case["structures"][0]["angle_deg"])
        if H is None:
            ride, cro = "n/a", "n/a"
        else:
            b, up, _ = croasdale(case, H)
            ride, cro = "%.3f / %.3f" % (H, H / math.sin(angle)), "%.3f" % ((b + up) / 1e3)
        corr = st.get("weight_correlation")
        commits = sorted({s["commit"][:7] + ("+" if s["uncommitted_changes"] else "") for s in prov["stretches"]})
        trend = st.get("peak_trend_slope_N_per_m")
        md.append("| [%s](validation/%s/fl.png) | %d | %d | %s | %.2f | %.3f | %.3f | %.3f | %d | %s | %s | %s | %s | %.2f | %d: %s |" % (
            r["name"], r["name"], r["elements"], r["seed"], state, L, st["max_line_load_kN_per_m"],
            raw["max_line_load_kN_per_m"], st["mean_line_load_kN_per_m"], st["events"],
            "n/a" if trend is None else "%+.0f" % trend, "n/a" if corr is None else "%.2f" % corr,
            ride, cro, prov["wall_s"] / 3600.0, len(prov["stretches"]), ", ".join(commits)))
    md.append("")
    b, _, per_m = croasdale(rows[0]["case"], 0.0)
    md.append("Croasdale (ISO 19906, the two terms for a plane, docs/theory.md \"Reference values\"): breaking "
              "%.1f N/m plus ride-up %.0f N/m per metre of ice on the slope, for the largest ride-up the run "
              "measured (`/loads/ride_up_height`, the top of the ice touching the plane)." % (b, per_m))
    md.append("")
    md.append("## Against the paper")
    md.append("")
    done = [r for r in rows if r["prov"]["status"] == "complete"]
    unfinished = [r for r in rows if r["prov"]["status"] != "complete"]
    for label, group in (("finished runs", done), ("runs so far, finished or not,", rows)):
        if not group or (group is rows and not unfinished):
            continue
        maxima = [r["stats"]["max_line_load_kN_per_m"] for r in group]
        mean_max = sum(maxima) / len(maxima)
        spread = (max(maxima) - min(maxima)) if len(maxima) > 1 else 0.0
        md.append("- Mean over the %d %s of the maximum line load (filtered): **%.3f kN/m**, %+.0f %% against "
                  "the paper's %.2f kN/m (its band: %.2f to %.2f kN/m); the paper's 2D model gave %.2f kN/m. "
                  "Range between runs: %.3f kN/m." % (
                      len(group), label, mean_max, 100 * (mean_max / PAPER - 1), PAPER, PAPER * (1 - PAPER_BAND),
                      PAPER * (1 + PAPER_BAND), PAPER_2D, spread))
    sizes = sorted({r["elements"] for r in rows})
    if len(sizes) > 1:
        # Over the pushed length every run has reached, so that unfinished
        # runs are compared on the same part of the case as finished ones.
        common = min(r["stats"]["L_end_m"] for r in rows)
        parts = []
        for n in sizes:
            g = [max_line_load_to(r, common) for r in rows if r["elements"] == n]
            parts.append("%d elements %.3f kN/m (%d run%s)" % (n, sum(g) / len(g), len(g), "" if len(g) == 1 else "s"))
        md.append("- By element count (the paper found no trend with element size), the mean of the maxima "
                  "(filtered) over %s: " % (
                      "the whole case" if common >= L_full - 1e-9 else "L <= %.2f m, the length every run has reached"
                      % common) + "; ".join(parts) + ".")
    if unfinished:
        md.append("- **Not finished:** " + "; ".join("%s at L = %.2f m of %g m%s" % (
            r["name"], r["stats"]["L_end_m"], L_full, time_left(r["prov"], duration)) for r in unfinished) +
            ". Their maxima are the maxima so far; each resumes from its committed checkpoint "
            "(cases/saarinen2000/ensemble.sh). A run's speed changes as rubble piles up, so the time left "
            "is a guide only.")
    md.append("")
    md.append("## Figures")
    md.append("")
    md.append("Envelope of the filtered F over the runs (min, max, mean on a common L grid; the paper's Figure 3):")
    md.append("")
    md.append("![envelope](validation/envelope.png)")
    md.append("")
    for r in rows:
        md.append("- %s: ![%s F-L](validation/%s/fl.png)" % (r["name"], r["name"], r["name"]))
    md.append("")
    r = shown_event(rows)
    if r:
        e = r["event"]["event"]
        whole = "--inset-record" in r["event"].get("render_options", [])  # event.py's later pictures
        inset = ("the inset is the run's whole F-L record (unfiltered)" if whole else
                 "the inset is the F-L record (unfiltered) of the stretch's run file drawn")
        md.append("### A peak event (the paper's Figure 4)")
        md.append("")
        md.append("%s, peak event %d: the filtered load peaks at %.2f kN/m at t = %.1f s (L = %.2f m); of the "
                  "runs' events whose frames the run files on the machine that ran them kept, the largest "
                  "(`cases/saarinen2000/event.py`). Four moments of the filtered load: ride-up (rising through "
                  "half the peak), the peak, the failure (falling below half the peak) and the drop (the "
                  "event's end); the stored frame nearest each (frames every 0.5 s). Colour: beam damage; "
                  "%s, with the moment's marker." % (
                      r["name"], e["index"] + 1, e["peak"]["F"] / r["case"]["structures"][0]["width"] / 1000.0,
                      e["peak"]["time"], e["peak"]["L"], inset))
        md.append("")
        for p in r["event"]["panels"]:
            md.append("- %s, t = %.1f s: ![%s](validation/%s/event/%s)" % (
                p["moment"], p["time_s"], p["moment"], r["name"], p["panel"]))
        md.append("")
    if discussion:
        md.append("## Discussion")
        md.append("")
        md.append(discussion.strip())
        md.append("")
    return "\n".join(md) + "\n"


def inline(text):
    text = html.escape(text, quote=False)
    text = re.sub(r"!\[([^\]]*)\]\(([^)]+)\)", r'<img alt="\1" src="\2">', text)
    text = re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r'<a href="\2">\1</a>', text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", text)
    text = re.sub(r"\*([^*]+)\*", r"<em>\1</em>", text)
    return re.sub(r"`([^`]+)`", r"<code>\1</code>", text)


def markdown_to_html(md):
    """The subset report_markdown and the discussion use: headings, lists,
    tables, paragraphs, images, links, bold, italics, code."""
    out = ['<!DOCTYPE html>', '<html><head><meta charset="utf-8"><title>Validation: Saarinen (2000)</title>',
           '<style>body{font-family:sans-serif;max-width:70em;margin:auto}table{border-collapse:collapse}'
           'td,th{border:1px solid #999;padding:2px 6px}img{max-width:100%}</style></head><body>']
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            out.append("<h%d>%s</h%d>" % (level, inline(line[level:].strip()), level))
            i += 1
        elif line.startswith("|"):
            head = [c.strip() for c in line.strip("|").split("|")]
            out.append("<table><tr>" + "".join("<th>%s</th>" % inline(c) for c in head) + "</tr>")
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                cells = [c.strip() for c in lines[i].strip("|").split("|")]
                out.append("<tr>" + "".join("<td>%s</td>" % inline(c) for c in cells) + "</tr>")
                i += 1
            out.append("</table>")
        elif line.startswith("- "):
            out.append("<ul>")
            while i < len(lines) and lines[i].startswith("- "):
                item = lines[i][2:]
                i += 1
                while i < len(lines) and lines[i].startswith("  ") and lines[i].strip():
                    item += " " + lines[i].strip()
                    i += 1
                out.append("<li>%s</li>" % inline(item))
            out.append("</ul>")
        else:
            para = []
            while i < len(lines) and lines[i].strip() and not lines[i].startswith(("#", "|", "- ")):
                para.append(lines[i])
                i += 1
            out.append("<p>%s</p>" % inline(" ".join(para)))
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    if len(sys.argv) not in (4, 5):
        fail("usage: report.py RESULTS OUT BIN [DISCUSSION]")
    results, out, bin_dir = sys.argv[1:4]
    discussion = ""
    if len(sys.argv) == 5:
        with open(sys.argv[4]) as f:
            discussion = f.read()
    os.makedirs(out, exist_ok=True)
    rows = analyse(results, out, bin_dir)
    if shown_event(rows):
        copy_event(shown_event(rows), out)
    md = report_markdown(rows, discussion)
    write(os.path.join(out, "validation.md"), md)
    write(os.path.join(out, "validation.html"), markdown_to_html(md))
    print("validation-report: wrote %s and %s (%d runs)" % (
        os.path.join(out, "validation.md"), os.path.join(out, "validation.html"), len(rows)))


if __name__ == "__main__":
    main()
