#!/usr/bin/env python3
"""The cost of a tapping study, from its run directories (shards or whole runs).

    tools/study_cost.py RUN_DIR [RUN_DIR ...] [--grains N] [--markdown]

For every finished or running chain it reads taps.csv (the exact step count of
every settled tap: the deposition is row 0, the taps follow) and, where the run
recorded it, summary.json's cpu_seconds (the CPU clock of the thread that ran the
chain, docs/outputs.md; null or absent for runs of binaries before checkpoint
format 4). It prints per Gamma point:

  chains, taps     the chains seen and their settled taps (deposition excluded)
  steps per tap    mean settle_steps over the taps (pulse + settling) [steps]
  CPU s per tap    measured: sum of cpu_seconds / taps over the chains that
                   recorded it (their deposition's CPU included, spread over
                   their taps) [CPU s]
  p-steps / CPU s  N x steps / cpu_seconds over the same chains [particle-steps/s]

and the total, with the projection of a design (points x replicas x taps per
chain) at the measured CPU s per tap. Only the project's outputs are read;
nothing is written.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys


def chains_of(run_dir):
    """(gamma, taps rows, cpu_seconds or None) for each chain directory that has a taps.csv."""
    summary_path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(summary_path):
        sys.exit("%s: no summary.json: not an arches run directory" % run_dir)
    with open(summary_path) as f:
        summary = json.load(f)
    out = []
    for point in summary.get("points", []):
        for rep in point.get("replicas", []):
            if rep.get("status") in ("other shard", "pending"):
                continue
            path = os.path.join(run_dir, rep["directory"], "taps.csv")
            if not os.path.isfile(path):
                continue
            with open(path) as f:
                rows = list(csv.DictReader(f))
            cpu = rep.get("cpu_seconds")
            out.append({"gamma": float(point["gamma"]), "rows": rows, "status": rep.get("status"),
                        "cpu": float(cpu) if isinstance(cpu, (int, float)) and cpu > 0 else None})
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="run directories (shards of one scenario, or whole runs)")
    ap.add_argument("--grains", type=int, default=None, help="N (default: /system/grains of the resolved scenario)")
    ap.add_argument("--design", default=None,
                    help="points,replicas,taps: project the study's CPU-hours at the measured cost per tap")
    a = ap.parse_args(argv)
    grains = a.grains
    if grains is None:
        with open(os.path.join(a.runs[0], "scenario.resolved.json")) as f:
            grains = int(json.load(f)["system"]["grains"])
    by_gamma = {}
    for run in a.runs:
        for c in chains_of(run):
            by_gamma.setdefault(c["gamma"], []).append(c)
    print("| Γ | chains (done) | taps | steps per tap | CPU s per tap (chains measured) | particle-steps per CPU s |")
    print("|---|---|---|---|---|---|")
    total = {"taps": 0, "steps": 0, "cpu": 0.0, "cpu_taps": 0, "cpu_steps": 0}
    for g in sorted(by_gamma):
        cs = by_gamma[g]
        taps = steps = 0
        cpu = 0.0
        cpu_taps = cpu_steps = measured = 0
        for c in cs:
            tap_rows = c["rows"][1:]  # row 0: the deposition's settle
            n = len(tap_rows)
            s = sum(int(r["settle_steps"]) for r in tap_rows)
            taps += n
            steps += s
            if c["cpu"] is not None and c["status"] == "done" and n > 0:
                # every step of the chain, its deposition's too, for the throughput
                last = c["rows"][-1]
                chain_steps = int(last["start_step"]) + int(last["settle_steps"])
                cpu += c["cpu"]
                cpu_taps += n
                cpu_steps += chain_steps
                measured += 1
        done = sum(1 for c in cs if c["status"] == "done")
        per_tap = "%.2f (%d)" % (cpu / cpu_taps, measured) if cpu_taps else "-"
        rate = "%.2e" % (grains * cpu_steps / cpu) if cpu > 0 else "-"
        print("| %g | %d (%d) | %d | %.3g | %s | %s |" % (g, len(cs), done, taps, steps / taps if taps else math.nan,
                                                         per_tap, rate))
        total["taps"] += taps
        total["steps"] += steps
        total["cpu"] += cpu
        total["cpu_taps"] += cpu_taps
        total["cpu_steps"] += cpu_steps
    per_tap = total["cpu"] / total["cpu_taps"] if total["cpu_taps"] else None
    print("| all | | %d | %.3g | %s | %s |" % (
        total["taps"], total["steps"] / total["taps"] if total["taps"] else math.nan,
        "%.2f" % per_tap if per_tap else "-",
        "%.2e" % (grains * total["cpu_steps"] / total["cpu"]) if total["cpu"] > 0 else "-"))
    if a.design and per_tap:
        points, replicas, taps = (int(v) for v in a.design.split(","))
        cpu_h = points * replicas * taps * per_tap / 3600.0
        print("\nDesign %d points x %d replicas x %d taps at %.2f CPU s per tap: %.3g CPU-hours"
              % (points, replicas, taps, per_tap, cpu_h))
    return 0


if __name__ == "__main__":
    sys.exit(main())
