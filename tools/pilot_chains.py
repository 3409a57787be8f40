#!/usr/bin/env python3
"""Per-chain table of a pilot (docs/reproduction.md, "Design"): for every finished
chain, phi and psi6 after the deposition, the mean and sd of phi and psi6 over
its last `--last` taps, and the first tap at which psi6 exceeds `--ordered`
(the chain has crystallized). Reads summary.json and every chain's taps.csv.

Usage: tools/pilot_chains.py RUN_DIR [--last 50] [--ordered 0.8]
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_design import finished_chains  # noqa: E402  (the same chains the design reads)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--last", type=int, default=50)
    ap.add_argument("--ordered", type=float, default=0.8)
    a = ap.parse_args()
    print(f"| Γ | replica | taps | φ, ψ6 after deposition | φ over the last {a.last} (mean ± sd) | "
          f"ψ6 over the last {a.last} | first tap with ψ6 > {a.ordered} |")
    print("|---|---|---|---|---|---|---|")
    for gamma, replica, rows in finished_chains(a.run):
        phi = [float(x["phi"]) for x in rows]
        psi = [float(x["psi6"]) for x in rows]
        tail, ptail = phi[-a.last:], psi[-a.last:]
        m = sum(tail) / len(tail)
        sd = math.sqrt(sum((v - m) ** 2 for v in tail) / (len(tail) - 1))
        first = next((int(x["tap"]) for x in rows if float(x["psi6"]) > a.ordered), None)
        print(f"| {gamma:g} | {replica} | {len(rows) - 1} | {phi[0]:.4f}, {psi[0]:.2f} | "
              f"{m:.4f} ± {sd:.4f} | {sum(ptail) / len(ptail):.2f} | {first if first is not None else 'never'} |")


if __name__ == "__main__":
    main()
