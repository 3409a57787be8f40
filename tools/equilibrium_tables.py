#!/usr/bin/env python3
"""Tables of docs/equilibrium.md from arches_equilibrium_paired outputs.

Usage: tools/equilibrium_tables.py [--errors=ERRORS.json [--skip=Q,...]] DIR [DIR ...]
       tools/equilibrium_tables.py --compact [--errors=N:ERRORS.json ...] DIR [DIR ...]
Each DIR holds paired.csv, trace.csv and capped.csv of one run (one N, one Gamma).
Prints, as markdown: where the time goes (trace), the cost of every candidate
(steps per tap: mean, median, max, capped fraction; taps >= 1, capped taps at
their full cost) and the paired changes (strict - candidate) per candidate.
Tap 0 (the deposition) is left out of every table. With --errors (the between-replica
errors written by equilibrium_ensemble.py --errors) it prints the decision table
instead: per candidate, (|mean paired change| + 2 s.e.) / (error / 10) for every
quantity, sorted by cost; a candidate passes if every ratio is below 1.
"""
import csv
import json
import math
import statistics
import sys
from collections import defaultdict


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def fmt(x, p=2):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if x == 0:
        return "0"
    return f"{x:.{p}g}" if abs(x) < 1e-2 or abs(x) >= 1e4 else f"{x:.{p + 1}g}"


ERROR_KEYS = [  # paired change -> the between-replica error of the same quantity (equilibrium_ensemble.py)
    ("phi", "phi", lambda r: float(r["dphi"])),
    ("psi6", "psi6", lambda r: float(r["dpsi6"])),
    ("coordination", "coordination 2 C_gg / N", lambda r: 2.0 * float(r["dgrain_contacts"]) / int(r["grains"])),
    ("in-arch", "in-arch fraction", lambda r: float(r["din_arch"])),
    ("F_n pile", "mean F_n, all contacts [mg]", lambda r: float(r["dfn_all"])),
    ("F_n slab", "mean F_n, slab [mg]", lambda r: float(r["dfn_slab"])),
    ("floor", "floor normal [mg]", lambda r: float(r["dfloor_normal"])),
    ("side normal", "side normal, mean of both [mg]",
     lambda r: 0.5 * (float(r["dleft_normal"]) + float(r["dright_normal"]))),
    ("side shear", "side shear, mean of both [mg]", lambda r: 0.5 * (float(r["dleft_shear"]) + float(r["dright_shear"]))),
]


def decision(paired, errors, skip=()):
    """Per candidate: (|mean change| + 2 s.e.) / (between-replica error / 10) for every quantity; < 1 passes."""
    print("\n## Decision: bias bound (|mean| + 2 s.e. of the paired change) over 1/10 of the between-replica error\n")
    keys = [k for k in ERROR_KEYS if k[1] in errors and k[0] not in skip]
    print("| candidate | configs | cost vs default | " + " | ".join(k[0] for k in keys) + " | worst | passes |")
    print("|---|---|---|" + "---|" * len(keys) + "---|---|")
    by = defaultdict(list)
    order = []
    for r in paired:
        if r["candidate"] not in order:
            order.append(r["candidate"])
        by[r["candidate"]].append(r)
    base = statistics.mean(int(r["steps"]) for r in by["default"])
    out = []
    for c in order:
        rs = by[c]
        cells, worst = [], 0.0
        for name, ek, f in keys:
            v = [f(r) for r in rs]
            v = [x for x in v if not math.isnan(x)]
            m = statistics.mean(v)
            se = statistics.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else 0.0
            ratio = (abs(m) + 2 * se) / (errors[ek] / 10.0)
            worst = max(worst, ratio)
            cells.append(f"{ratio:.2f}")
        cost = statistics.mean(int(r["steps"]) for r in rs) / base
        out.append((cost, c, len(rs), cells, worst))
    for cost, c, n, cells, worst in sorted(out):
        print(f"| {c} | {n} | {cost:.2f} | " + " | ".join(cells) + f" | {worst:.2f} | {'yes' if worst < 1 else 'no'} |")


def compact(dirs, error_files):
    """One row per candidate, one column per (N, Gamma): mean steps per tap, its ratio to the
    default on the same settles, capped taps, and the worst decision ratio (errors by N).
    A candidate watched in several runs of the same (N, Gamma) is taken from the run with most taps."""
    runs = {}
    for d in dirs:
        rs = [r for r in rows(f"{d}/paired.csv") if int(r["tap"]) > 0]
        if not rs:
            continue
        key = (int(rs[0]["grains"]), float(rs[0]["gamma"]))
        for c in {r["candidate"] for r in rs}:
            mine = [r for r in rs if r["candidate"] == c]
            base = [r for r in rs if r["candidate"] == "default"]
            if (c, key) not in runs or len(mine) > len(runs[(c, key)][0]):
                runs[(c, key)] = (mine, base)
    points = sorted({k for _, k in runs})
    cands = sorted({c for c, _ in runs}, key=lambda c: (c != "default", c))
    print("| candidate | " + " | ".join(f"N = {n}, Gamma = {g:g}: steps (vs default), capped, worst" for n, g in points) + " |")
    print("|---|" + "---|" * len(points))
    for c in cands:
        cells = []
        for n, g in points:
            if (c, (n, g)) not in runs:
                cells.append("-")
                continue
            mine, base = runs[(c, (n, g))]
            m = statistics.mean(int(r["steps"]) for r in mine)
            b = statistics.mean(int(r["steps"]) for r in base)
            cap = sum(int(r["capped"]) for r in mine)
            worst = ""
            errors = error_files.get(n)
            if errors:
                w = 0.0
                for name, ek, f in ERROR_KEYS:
                    if ek not in errors or (n <= 512 and name == "F_n slab") or (n > 512 and name == "F_n pile"):
                        continue
                    v = [x for x in (f(r) for r in mine) if not math.isnan(x)]
                    se = statistics.stdev(v) / math.sqrt(len(v)) if len(v) > 1 else 0.0
                    w = max(w, (abs(statistics.mean(v)) + 2 * se) / (errors[ek] / 10.0))
                worst = f", {w:.2f}" + ("" if w < 1 else " (fails)")
            cells.append(f"{m:.3g} ({m / b:.2f}), {cap}/{len(mine)}{worst}")
        print(f"| {c} | " + " | ".join(cells) + " |")


def main(dirs):
    if dirs and dirs[0] == "--compact":
        error_files = {}
        while len(dirs) > 1 and dirs[1].startswith("--errors"):
            n, path = dirs[1].split("=", 1)[1].split(":", 1)
            with open(path) as f:
                error_files[int(n)] = json.load(f)
            dirs = dirs[1:]
        compact(dirs[1:], error_files)
        return
    errors, skip = None, ()
    if dirs and dirs[0].startswith("--errors="):
        with open(dirs[0].split("=", 1)[1]) as f:
            errors = json.load(f)
        dirs = dirs[1:]
    if dirs and dirs[0].startswith("--skip="):
        skip = tuple(dirs[0].split("=", 1)[1].split(","))
        dirs = dirs[1:]
    paired, trace, capped = [], [], []
    for d in dirs:
        paired += [r for r in rows(f"{d}/paired.csv") if int(r["tap"]) > 0]
        trace += [r for r in rows(f"{d}/trace.csv") if int(r["tap"]) > 0]
        capped += [r for r in rows(f"{d}/capped.csv") if int(r["tap"]) > 0]
    if errors is not None:
        decision(paired, errors, skip)
        return

    print("## Where the time goes (median over taps of the step at which each condition holds for good)\n")
    conds = ["force", "speed", "no_sliding", "no_births_deaths", "rattler_fraction", "all", "ke_1e-6", "ke_1e-8",
             "ke_1e-10", "bear_all"]
    print("| N | Gamma | taps | default steps (median) | " + " | ".join(conds) + " | last to hold (count) | longest broken quiet stretch |")
    print("|---|---|---|---|" + "---|" * len(conds) + "---|---|")
    groups = defaultdict(list)
    for r in trace:
        groups[(int(r["grains"]), float(r["gamma"]))].append(r)
    for (n, g), rs in sorted(groups.items()):
        cells = []
        for c in conds:
            v = [int(r[c]) for r in rs]
            never = sum(1 for x in v if x < 0)
            ok = [x for x in v if x >= 0]
            s = f"{statistics.median(ok):.3g}" if ok else "never"
            if never and ok:
                s += f" ({never} never)"
            cells.append(s)
        last = defaultdict(int)
        for r in rs:
            base = ["force", "speed", "no_sliding", "no_births_deaths", "rattler_fraction"]
            t = {c: int(r[c]) if int(r[c]) >= 0 else 10**12 for c in base}
            m = max(t.values())
            for c in base:
                if t[c] == m:
                    last[c] += 1
        lasts = ", ".join(f"{k} {v}" for k, v in sorted(last.items(), key=lambda kv: -kv[1]))
        broken = max(int(r["longest_broken_quiet"]) for r in rs)
        med = statistics.median(int(r["default_steps"]) for r in rs)
        print(f"| {n} | {g:g} | {len(rs)} | {med:.3g} | " + " | ".join(cells) + f" | {lasts} | {broken} |")

    print("\n## Cost per tap (steps from the tap's start; capped taps at their cap)\n")
    print("| candidate | N | taps | mean | median | max | capped | mean vs default |")
    print("|---|---|---|---|---|---|---|---|")
    by = defaultdict(list)
    for r in paired:
        by[(r["candidate"], int(r["grains"]))].append(r)
    order = []
    for r in paired:
        if r["candidate"] not in order:
            order.append(r["candidate"])
    sizes = sorted({int(r["grains"]) for r in paired})
    default_mean = {n: statistics.mean(int(r["steps"]) for r in by[("default", n)]) for n in sizes if ("default", n) in by}
    for c in order:
        for n in sizes:
            rs = by.get((c, n))
            if not rs:
                continue
            s = [int(r["steps"]) for r in rs]
            cap = sum(int(r["capped"]) for r in rs)
            ratio = statistics.mean(s) / default_mean[n] if n in default_mean else float("nan")
            print(f"| {c} | {n} | {len(s)} | {statistics.mean(s):.3g} | {statistics.median(s):.3g} | {max(s):.3g} | "
                  f"{cap}/{len(s)} | {ratio:.2f} |")

    print("\n## Paired changes, strict - candidate (mean |d| / max |d| over the configurations)\n")
    qs = [("dphi", "phi"), ("dgrain_contacts", "grain contacts"), ("supports_changed", "supports changed"),
          ("din_arch", "in-arch fraction"), ("dfn_all", "mean F_n, pile [mg]"), ("dfn_slab", "mean F_n, slab [mg]"),
          ("dfloor_normal", "floor normal [mg]"), ("dside_normal", "side normal [mg]"),
          ("dside_shear", "side shear [mg]"), ("dpsi6", "psi6")]
    print("| candidate | N | configs | strict capped | " + " | ".join(q[1] for q in qs) + " |")
    print("|---|---|---|---|" + "---|" * len(qs) + "")
    for c in order:
        for n in sizes:
            rs = by.get((c, n))
            if not rs:
                continue
            cells = []
            for key, _ in qs:
                if key == "dside_normal":
                    v = [max(abs(float(r["dleft_normal"])), abs(float(r["dright_normal"]))) for r in rs]
                elif key == "dside_shear":
                    v = [max(abs(float(r["dleft_shear"])), abs(float(r["dright_shear"]))) for r in rs]
                else:
                    v = [abs(float(r[key])) for r in rs if not math.isnan(float(r[key]))]
                cells.append(f"{fmt(statistics.mean(v))} / {fmt(max(v))}" if v else "-")
            sc = sum(int(r["strict_capped"]) for r in rs)
            print(f"| {c} | {n} | {len(rs)} | {sc} | " + " | ".join(cells) + " |")

    print("\n## Paired changes, signed: mean +- standard error over the configurations (the bias of a stop)\n")
    qs2 = [("dphi", "phi"), ("dcoord", "coordination 2 C_gg / N"), ("supports_changed", "supports changed"),
           ("din_arch", "in-arch fraction"), ("dfn_all", "mean F_n, pile [mg]"), ("dfn_slab", "mean F_n, slab [mg]"),
           ("dfloor_normal", "floor normal [mg]"), ("dleft_normal", "left normal [mg]"),
           ("dleft_shear", "left shear [mg]"), ("dpsi6", "psi6")]
    print("| candidate | N | " + " | ".join(q[1] for q in qs2) + " |")
    print("|---|---|" + "---|" * len(qs2))
    for c in order:
        for n in sizes:
            rs = by.get((c, n))
            if not rs:
                continue
            cells = []
            for key, _ in qs2:
                if key == "dcoord":
                    v = [2.0 * float(r["dgrain_contacts"]) / int(r["grains"]) for r in rs]
                else:
                    v = [float(r[key]) for r in rs if not math.isnan(float(r[key]))]
                if len(v) > 1:
                    cells.append(f"{fmt(statistics.mean(v))} ± {fmt(statistics.stdev(v) / math.sqrt(len(v)))}")
                else:
                    cells.append("-")
            print(f"| {c} | {n} | " + " | ".join(cells) + " |")

    if capped:
        print("\n## Capped taps: the grain that holds the decision back\n")
        print("| N | Gamma | tap | candidate | grain | height [d] | speed | v | R omega | contacts | F_n of its contacts [mg] | sliding |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in capped:
            print(f"| {r['grains']} | {r['gamma']} | {r['tap']} | {r['candidate']} | {r['grain']} | {r['height']} | "
                  f"{r['speed']} | {r['v']} | {r['r_omega']} | {r['contacts']} | {r['normal_forces']} | {r['sliding']} |")


if __name__ == "__main__":
    main(sys.argv[1:])
