"""The steady-state tapping table of a run (docs/model.md, the bidisperse pilot): per Gamma, from
the run's analysis.json (its recorded taps) and every replica's taps.csv (the drift of phi from the
first half of a chain's taps to the second, and from its third quarter to its fourth).

  tapping_table.py RUN_DIR
"""
import csv
import glob
import json
import os
import statistics as st
import sys

run = sys.argv[1]
a = json.load(open(os.path.join(run, "analysis.json")))
def mv(p, k):
    v = p.get(k)
    if isinstance(v, dict): return v.get("mean"), v.get("sem")
    return v, None
print("| Γ | M | φ, recorded taps | Δφ, first half of the taps → second | Δφ, third quarter → fourth | ψ6 | in-arch fraction | largest arch | mixing index | steady |")
print("|---|---|---|---|---|---|---|---|---|---|")
for k, p in enumerate(a["points"]):
    reps = sorted(glob.glob(os.path.join(run, "point_%03d" % k, "replica_*", "taps.csv")))
    d, late = [], []
    for f in reps:
        rows = list(csv.DictReader(open(f)))
        phi = [float(r["phi"]) for r in rows if r["tap"] != "0"]  # tap 0: the deposit
        half = len(phi) // 2
        if half < 2:
            continue
        d.append(st.mean(phi[half:2 * half]) - st.mean(phi[:half]))
        q = len(phi) // 4  # the last two quarters of the chain: is it still drifting at its end?
        if q >= 2:
            late.append(st.mean(phi[3 * q:4 * q]) - st.mean(phi[2 * q:3 * q]))
    def drift(v):
        return "%+.4f ± %.4f" % (st.mean(v), st.stdev(v) / len(v) ** 0.5) if len(v) > 1 else "n/a"
    dphi, dlate = drift(d), drift(late)
    phi, phis = mv(p, "phi"); psi, psis = mv(p, "psi6"); ia, ias = mv(p, "in_arch_fraction")
    mix = p.get("mixing_index") or p.get("neighbour_mixing")
    if isinstance(mix, dict): mix = mix.get("mean", mix.get("mixing_index"))
    conv = p.get("convergence", {})
    steady = conv.get("steady") if isinstance(conv, dict) else None
    print("| %.2f | %s | %.4f ± %.4f | %s | %s | %.3f ± %.3f | %.3f ± %.3f | %s | %s | %s |" % (
        p["gamma"], p.get("replicas"), phi, phis or 0, dphi, dlate, psi, psis or 0, ia or 0, ias or 0,
        p.get("largest_arch"), ("%.3f" % mix) if isinstance(mix, (int, float)) else "n/a",
        "yes" if steady else "no"))
