#!/usr/bin/env python3
"""The steady-state tapping table of a run (docs/model.md, the bidisperse mix): one row per Gamma,
from the run's analysis.json (its recorded taps) and every replica's taps.csv (the drift of phi from
the first half of a chain's taps to the second, and from its third quarter to its fourth).

  tapping_table.py RUN_DIR [RUN_DIR ...] [--chains CHAIN_RUN_DIR ...]

Each RUN_DIR holds an analysis.json (and scenario.resolved.json). Several are the shards of one
study analysed one by one (`arches analyze SHARD --out DIR`): a point's row comes from the analysis
that has it. The drifts are read from the taps.csv of the chains in the --chains run directories
(default: the RUN_DIRs), matched to the row by Gamma, over the chains that are done (chain.json).
M is the number of replicas the analysis pooled: with M = 1 the error is the chain's own, a lower
bound (docs/outputs.md, "Replicas").
"""
import argparse
import csv
import glob
import json
import os
import statistics as st
import sys


def fail(msg):
    print("tapping_table: error: " + msg, file=sys.stderr)
    sys.exit(1)


def load(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: cannot be read as %s (%s)" % (path, what, e))


def mean_sem(p, key):
    v = p.get(key)
    if isinstance(v, dict):
        return v.get("mean"), v.get("sem")
    return v, None


def drifts(chain_dir):
    """phi's mean over the second half of a chain's taps minus the first, and over its fourth
    quarter minus its third (None where the chain is too short)."""
    with open(os.path.join(chain_dir, "taps.csv")) as f:
        phi = [float(r["phi"]) for r in csv.DictReader(f) if r["tap"] != "0"]  # tap 0: the deposit
    half, q = len(phi) // 2, len(phi) // 4
    whole = st.mean(phi[half:2 * half]) - st.mean(phi[:half]) if half >= 2 else None
    late = st.mean(phi[3 * q:4 * q]) - st.mean(phi[2 * q:3 * q]) if q >= 2 else None
    return whole, late


def drift_text(values):
    v = [x for x in values if x is not None]
    if len(v) == 1:
        return "%+.4f (one chain)" % v[0]
    return "%+.4f ± %.4f" % (st.mean(v), st.stdev(v) / len(v) ** 0.5) if v else "n/a"


def value_text(p, key, digits):
    m, s = mean_sem(p, key)
    if m is None:
        return "n/a"
    return "%.*f ± %.*f" % (digits, m, digits, s or 0.0) if s is not None else "%.*f" % (digits, m)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="directories holding analysis.json")
    ap.add_argument("--chains", action="append", default=[],
                    help="a run directory whose point_*/replica_*/taps.csv the drifts are read from "
                         "(default: the RUN_DIRs themselves)")
    a = ap.parse_args()
    chain_dirs = {}  # Gamma -> its replicas' chain directories
    for run in a.chains or a.runs:
        sc = load(os.path.join(run, "scenario.resolved.json"), "a resolved scenario")
        for k, g in enumerate(sc["protocol"]["gamma"]):
            found = sorted(d for d in glob.glob(os.path.join(run, "point_%03d" % k, "replica_*"))
                           if os.path.isfile(os.path.join(d, "taps.csv")))
            if found:
                chain_dirs.setdefault(g, []).extend(found)
    rows = {}
    for run in a.runs:
        for p in load(os.path.join(run, "analysis.json"), "an analysis")["points"]:
            if p["gamma"] in rows:
                fail("Gamma = %g is in two analyses (%s and another)" % (p["gamma"], run))
            rows[p["gamma"]] = p
    print("| Γ | M | φ, recorded taps | Δφ, first half of the taps → second | Δφ, third quarter → fourth | ψ6 "
          "| in-arch fraction | in-arch, large | in-arch, small | largest arch | mixing index | steady |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for g in sorted(rows):
        p = rows[g]
        # Only the replicas the analysis pooled: a chain still discarding has no recorded taps.
        d = [drifts(c) for c in chain_dirs.get(g, [])
             if os.path.isfile(os.path.join(c, "chain.json"))]
        mix, _ = mean_sem(p, "mixing_index")
        conv = p.get("convergence", {})
        print("| %.2f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            g, p.get("replicas"), value_text(p, "phi", 4), drift_text([x for x, _ in d]),
            drift_text([y for _, y in d]), value_text(p, "psi6", 3), value_text(p, "in_arch_fraction", 3),
            value_text(p, "in_arch_fraction_large", 3), value_text(p, "in_arch_fraction_small", 3),
            p.get("largest_arch"), "%.3f" % mix if isinstance(mix, (int, float)) else "n/a",
            "yes" if isinstance(conv, dict) and conv.get("steady") else "no"))


if __name__ == "__main__":
    main()
