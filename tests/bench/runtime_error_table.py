#!/usr/bin/env python3
"""Table and plot of run time against error (tests/bench/runtime_error.sh).

  runtime_error_table.py OUT RUNS REFERENCE_DT CASE_DT UNTIL

Reads OUT/analytic.jsonl (bench_runtime_error), OUT/saarinen.jsonl (one
line per Saarinen run) and the runs' RUNS/*/result.json; writes OUT/table.md and OUT/runtime_error.png
(gnuplot): relative error against CPU time, the defaults marked. For the
Saarinen case the error of a setting (time step, skin, overlap refresh) is
the difference of its seed mean from the reference's seed mean (finest time
step, default skin, every overlap exact), relative to the reference; the
yardstick is the reference's spread between seeds (sample standard
deviation over the mean). Runs recorded before the refresh was swept had
every overlap exact (refresh 1).
"""
import glob
import json
import os
import statistics
import subprocess
import sys

out, runs_dir = sys.argv[1], sys.argv[2]
reference_dt, case_dt, until = float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
SPEED = 0.05  # the case's drive.speed [m/s]: L = speed x t


def setting(r):
    """A run's setting: time step, skin, overlap refresh."""
    return r["dt_s"], r["skin_m"], r.get("overlap_refresh_steps", 1)


def lines(path):
    with open(path) as f:
        return [json.loads(l) for l in f if l.strip()]


analytic = lines(os.path.join(out, "analytic.jsonl"))
runs = lines(os.path.join(out, "saarinen.jsonl"))
# Each run's F-L record by its hash (result.json): a setting that only saves
# work (the skin) must leave the record byte for byte; one that approximates
# (the overlap refresh) changes it.
records = {}
for path in glob.glob(os.path.join(runs_dir, "*", "result.json")):
    with open(path) as f:
        r = json.load(f)
    records[(r["seed"],) + setting(r)] = r["record_sha256"]

md = ["# Run time against error", "",
      "Made by `tests/bench/runtime_error.sh` (`make runtime-error`); CPU time of one thread per run. "
      "Defaults (the value each test or the case uses) in **bold**.", "",
      "## Analytic verification scenarios", "",
      "| scenario | error measure | setting | value | dt [s] | steps | error | CPU [s] |",
      "|---|---|---|---:|---:|---:|---:|---:|"]
for r in analytic:
    value = "0 (derived)" if r["setting"] == "skin_m" and r["value"] == 0 else "%g" % r["value"]
    if r["default"]:
        value = "**%s**" % value
    md.append("| %s | %s | %s | %s | %.3g | %d | %.3g | %.3g |" % (
        r["scenario"], r["measure"].replace("|", "\\|"), r["setting"], value, r["dt_s"], r["steps"], r["error"], r["cpu_s"]))

# Saarinen: group the runs by setting (dt, skin, refresh), seeds within.
groups = {}
for r in runs:
    groups.setdefault(setting(r), []).append(r)
DEFAULT = (case_dt, 0.0, 1)
reference = groups.get((reference_dt, 0.0, 1), [])
metrics = [("max_line_load_kN_per_m", "max q"), ("mean_line_load_kN_per_m", "mean q"), ("events", "events")]


def mean(group, key):
    return statistics.fmean(float(r[key]) for r in group)


def spread(group, key):  # sample standard deviation over the mean
    values = [float(r[key]) for r in group]
    m = statistics.fmean(values)
    return statistics.stdev(values) / m if len(values) > 1 and m != 0 else float("nan")


md += ["", "## Saarinen case to t = %g s (L = %g m)" % (until, SPEED * until), "",
       "Seed means; error = |mean - reference mean| / reference mean, reference: dt = %g s, derived skin, "
       "every overlap exact (%d seeds). The yardstick of what an error means in this chaotic process is the reference's spread "
       "between seeds (standard deviation / mean)." % (reference_dt, len(reference)), ""]
md.append("| dt [s] | skin [m] | overlap refresh [steps] | seeds | CPU per run [s] | max q [kN/m] | mean q [kN/m] | events | "
          "error max q | error mean q | error events | max q, filtered [kN/m] | error max q, filtered | "
          "record as at the case's defaults |")
md.append("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
# The maximum after the validation report's low-pass: only in the runs made
# since it was recorded ("-" where a group or the reference lacks it).
FILTERED = "max_line_load_filtered_kN_per_m"


def has(group, key):
    return bool(group) and all(key in r for r in group)
saarinen_points = []
for (dt, skin, refresh), g in sorted(groups.items()):
    errors = []
    for key, _ in metrics:
        ref = mean(reference, key) if reference else float("nan")
        errors.append(abs(mean(g, key) - ref) / ref if reference and ref != 0 else float("nan"))
    default = (dt, skin, refresh) == DEFAULT
    label = ("**%g**" if default else "%g") % dt
    same = [(r["seed"], dt, skin, refresh) in records and
            records[(r["seed"], dt, skin, refresh)] == records.get((r["seed"],) + DEFAULT) for r in g]
    identical = "-" if dt != case_dt or default else "byte for byte" if all(same) else "differs"
    # A run made before the filtered maximum was recorded whose record is the
    # default run's byte for byte has the default's filtered maximum.
    source = g if has(g, FILTERED) else groups.get(DEFAULT, []) if identical == "byte for byte" else []
    filtered_known = has(source, FILTERED) and has(reference, FILTERED)
    e_filtered = (abs(mean(source, FILTERED) - mean(reference, FILTERED)) / mean(reference, FILTERED)
                  if filtered_known else float("nan"))
    note = "" if source is g else " (the same record)"
    filtered = "%.4g%s" % (mean(source, FILTERED), note) if has(source, FILTERED) else "-"
    filtered_error = "%.3g" % e_filtered if filtered_known else "-"
    md.append("| %s | %s | %s | %d | %.3g | %.4g | %.4g | %.3g | %.3g | %.3g | %.3g | %s | %s | %s |" % (
        label, "0 (derived)" if skin == 0 else "%g" % skin, ("**%d**" if refresh == 1 else "%d") % refresh, len(g),
        mean(g, "cpu_s"),
        mean(g, metrics[0][0]), mean(g, metrics[1][0]), mean(g, "events"), *errors, filtered, filtered_error,
        identical))
    saarinen_points.append((dt, skin, refresh, mean(g, "cpu_s"), errors[0], errors[1], e_filtered, default))
if reference:
    md += ["", "Spread between seeds at the reference: " + ", ".join(
        "%s %.3g" % (name, spread(reference, key)) for key, name in metrics) +
        (", max q filtered %.3g" % spread(reference, FILTERED) if has(reference, FILTERED) else "") + "."]
with open(os.path.join(out, "table.md"), "w") as f:
    f.write("\n".join(md) + "\n")

# Plot data: one block per scenario and setting (gnuplot index), defaults apart.
FLOOR = 1e-9  # a zero error is drawn here on the log axis
with open(os.path.join(out, "analytic.dat"), "w") as f, open(os.path.join(out, "defaults.dat"), "w") as d:
    series = []
    for r in analytic:
        key = (r["scenario"], r["setting"])
        if key not in series:
            if series:
                f.write("\n\n")
            series.append(key)
        f.write("%g %g\n" % (r["cpu_s"], max(r["error"], FLOOR)))
        if r["default"]:
            d.write("%g %g\n" % (r["cpu_s"], max(r["error"], FLOOR)))
# Columns: CPU, error of max q unfiltered, of mean q, of max q filtered (NaN
# where not recorded), default, skin, label, refresh. The time steps and the
# refreshes are labelled; the larger skins lie on the case's dt (their
# records are the same bytes).
with open(os.path.join(out, "saarinen.dat"), "w") as f:
    for dt, skin, refresh, cpu, e_max, e_mean, e_filtered, default in saarinen_points:
        label = "refresh %d" % refresh if refresh > 1 else "dt %g s" % dt if skin == 0 else ""
        f.write("%g %g %g %g %d %g \"%s\" %d\n" % (cpu, e_max, e_mean, e_filtered, default, skin, label, refresh))
# The validation report's measure is the filtered maximum: the plot uses it
# (and its spread between seeds as the yardstick) when every run has it.
filtered_plot = all(p[6] == p[6] for p in saarinen_points) and has(reference, FILTERED)
max_column, max_key = (4, FILTERED) if filtered_plot else (2, metrics[0][0])
yardstick = spread(reference, max_key) if len(reference) > 1 else float("nan")

plots = ", ".join("'analytic.dat' index %d with linespoints title '%s: %s'" % (k, s, p) for k, (s, p) in enumerate(series))
gp = """set terminal pngcairo size 1400,600 noenhanced
set output 'runtime_error.png'
set multiplot layout 1,2
set logscale xy
set xlabel 'CPU time per run [s] (one thread)'
set ylabel 'relative error against the closed form'
set title 'Analytic verification scenarios (zero drawn at %g)'
set key outside right top font ',8'
plot %s, 'defaults.dat' with points pointtype 6 pointsize 3 linecolor rgb 'black' title 'defaults'
unset logscale y
set logscale x
set ylabel 'relative error of the seed mean against the reference'
set title 'Saarinen case to L = %g m (reference dt = %g s)'
set key inside left top
""" % (FLOOR, plots, SPEED * until, reference_dt)
if saarinen_points:
    max_title = "max line load, 1 Hz low-pass" if filtered_plot else "max line load"
    if yardstick == yardstick:  # not NaN
        gp += "plot %g with lines dashtype 2 linecolor rgb 'gray' title 'spread between seeds (%s)', \\\n" % (
            yardstick, max_title)
    else:
        gp += "plot \\\n"
    gp += "  'saarinen.dat' using 1:($6 == 0 && $8 == 1 ? $%d : 1/0) with points pointtype 7 title '%s', \\\n" % (
        max_column, max_title)
    gp += ("  'saarinen.dat' using 1:($8 > 1 ? $%d : 1/0) with points pointtype 9 pointsize 2 "
           "title 'overlaps updated between exact ones, max (at the case dt)', \\\n" % max_column)
    gp += ("  'saarinen.dat' using 1:($6 > 0 ? $%d : 1/0) with points pointtype 12 pointsize 2 "
           "title 'larger skins, max (at the case dt)', \\\n" % max_column)
    if filtered_plot:
        gp += "  'saarinen.dat' using 1:2 with points pointtype 4 title 'max line load, unfiltered', \\\n"
    gp += ("  'saarinen.dat' using 1:3 with points pointtype 5 title 'mean line load', \\\n"
           "  'saarinen.dat' using 1:%d:7 with labels offset 0,1.2 font ',8' notitle, \\\n"
           "  'saarinen.dat' using 1:($5 > 0 ? $%d : 1/0) with points pointtype 6 pointsize 3 linecolor rgb 'black' "
           "title 'default'\n" % (max_column, max_column))
gp += "unset multiplot\n"
with open(os.path.join(out, "runtime_error.gp"), "w") as f:
    f.write(gp)
subprocess.run(["gnuplot", "runtime_error.gp"], cwd=out, check=True)
print("runtime-error: %s and %s" % (os.path.join(out, "table.md"), os.path.join(out, "runtime_error.png")))
