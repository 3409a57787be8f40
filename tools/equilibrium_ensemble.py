#!/usr/bin/env python3
"""Ensemble comparison of equilibrium criteria (docs/equilibrium.md).

Usage: tools/equilibrium_ensemble.py [--errors=OUT.json] NAME=RUN_DIR [NAME=RUN_DIR ...]
Each RUN_DIR is an `arches run` output of one Gamma point with M replicas
(point_000/replica_r/taps.csv, point_000/analysis.json or analysis.json).
Per run: the mean over replicas of each replica's mean over its recorded taps,
and the between-replica error sem = sd(replica means) / sqrt(M); then the
difference of every run from the first one in units of the combined error.
Also the cost: settle steps per tap (all taps after the deposition, capped taps
at their cap): mean, median, max and the capped fraction. --errors writes the
first run's between-replica errors by quantity (equilibrium_tables.py --errors).
"""
import csv
import glob
import json
import math
import os
import statistics
import sys


def replica_rows(run):
    out = []
    for d in sorted(glob.glob(os.path.join(run, "point_000", "replica_*"))):
        with open(os.path.join(d, "taps.csv")) as f:
            out.append(list(csv.DictReader(f)))
    return out


def analysis_point(run):
    with open(os.path.join(run, "analysis.json")) as f:
        return json.load(f)["points"][0]


def replica_means(point, key):
    s = point.get(key) or point.get("slab_means", {}).get(key)
    return s["replica_means"] if isinstance(s, dict) and "replica_means" in s else None


TAP_COLUMNS = [
    ("phi", lambda r: float(r["phi"])),
    ("psi6", lambda r: float(r["psi6"])),
    ("coordination (2 C_gg + C_w) / N", lambda r: float(r["mean_coordination"])),
    ("mean F_n, all contacts [mg]", lambda r: float(r["mean_normal_force"])),
    ("floor normal [mg]", lambda r: float(r["floor_normal"])),
    ("side normal, mean of both [mg]", lambda r: 0.5 * (float(r["left_wall_normal"]) + float(r["right_wall_normal"]))),
    ("side shear, mean of both [mg]", lambda r: 0.5 * (float(r["left_wall_shear"]) + float(r["right_wall_shear"]))),
]
ANALYSIS_KEYS = [("in-arch fraction", "in_arch_fraction"), ("coordination 2 C_gg / N", "coordination"),
                 ("mean F_n, slab [mg]", "all_fn")]


def summarize(run):
    reps = replica_rows(run)
    res = {}
    for name, f in TAP_COLUMNS:
        means = [statistics.mean(f(r) for r in rows if r["recorded"] == "1") for rows in reps]
        res[name] = means
    point = analysis_point(run)
    for name, key in ANALYSIS_KEYS:
        v = replica_means(point, key)
        if v:
            res[name] = v
    steps = [int(r["settle_steps"]) for rows in reps for r in rows if int(r["tap"]) > 0]
    capped = sum(int(r["capped"]) for rows in reps for r in rows if int(r["tap"]) > 0)
    dep = [int(r["settle_steps"]) for rows in reps for r in rows if int(r["tap"]) == 0]
    taps = [sum(1 for r in rows if r["recorded"] == "1") for rows in reps]
    return res, steps, capped, dep, taps


def ms(v):
    m = statistics.mean(v)
    se = statistics.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
    return m, se


def main(args):
    errors_out = None
    if args and args[0].startswith("--errors="):
        errors_out = args[0].split("=", 1)[1]
        args = args[1:]
    runs = [a.split("=", 1) for a in args]
    data = {name: summarize(d) for name, d in runs}
    names = [n for n, _ in runs]
    first = names[0]
    print("| quantity | " + " | ".join(f"{n} (mean ± between-replica sem)" for n in names) + " | " +
          " | ".join(f"{n} - {first} [combined sem]" for n in names[1:]) + " |")
    print("|---|" + "---|" * (2 * len(names) - 1))
    for q in data[first][0]:
        cells, diffs = [], []
        m0, s0 = ms(data[first][0][q])
        for n in names:
            if q not in data[n][0]:
                cells.append("-")
                continue
            m, s = ms(data[n][0][q])
            cells.append(f"{m:.5g} ± {s:.2g}")
            if n != first:
                c = math.hypot(s, s0)
                diffs.append(f"{m - m0:+.3g} ({(m - m0) / c:+.2f})" if c > 0 else f"{m - m0:+.3g}")
        print(f"| {q} | " + " | ".join(cells) + " | " + " | ".join(diffs) + " |")
    if errors_out:  # the first run's between-replica errors, for equilibrium_tables.py --errors
        with open(errors_out, "w") as f:
            json.dump({q: ms(v)[1] for q, v in data[first][0].items()}, f, indent=1)
    print("\n| run | replicas | recorded taps per replica | steps per tap: mean | median | max | capped | deposition steps (mean) |")
    print("|---|---|---|---|---|---|---|---|")
    for n in names:
        _, steps, capped, dep, taps = data[n]
        print(f"| {n} | {len(taps)} | {taps[0] if taps else 0} | {statistics.mean(steps):.3g} | "
              f"{statistics.median(steps):.3g} | {max(steps):.3g} | {capped}/{len(steps)} | {statistics.mean(dep):.3g} |")


if __name__ == "__main__":
    main(sys.argv[1:])
