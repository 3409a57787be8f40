#!/usr/bin/env python3
"""Tables of docs/equilibrium.md from arches_equilibrium_paired outputs.

Usage: tools/equilibrium_tables.py DIR [DIR ...]
Each DIR holds paired.csv, trace.csv and capped.csv of one run (one N, one Gamma).
Prints, as markdown: where the time goes (trace), the cost of every candidate
(steps per tap: mean, median, max, capped fraction; taps >= 1, capped taps at
their full cost) and the paired changes (strict - candidate) per candidate.
Tap 0 (the deposition) is left out of every table.
"""
import csv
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


def main(dirs):
    paired, trace, capped = [], [], []
    for d in dirs:
        paired += [r for r in rows(f"{d}/paired.csv") if int(r["tap"]) > 0]
        trace += [r for r in rows(f"{d}/trace.csv") if int(r["tap"]) > 0]
        capped += [r for r in rows(f"{d}/capped.csv") if int(r["tap"]) > 0]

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

    if capped:
        print("\n## Capped taps: the grain that holds the decision back\n")
        print("| N | Gamma | tap | candidate | grain | height [d] | speed | v | R omega | contacts | F_n of its contacts [mg] | sliding |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for r in capped:
            print(f"| {r['grains']} | {r['gamma']} | {r['tap']} | {r['candidate']} | {r['grain']} | {r['height']} | "
                  f"{r['speed']} | {r['v']} | {r['r_omega']} | {r['contacts']} | {r['normal_forces']} | {r['sliding']} |")


if __name__ == "__main__":
    main(sys.argv[1:])
