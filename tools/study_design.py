#!/usr/bin/env python3
"""The design of the paper's study from a pilot run (docs/reproduction.md, "Design").

A pilot records every tap of M replicas from their depositions on
(scenarios/pilot_n512.json, pilot_n2048.json). From its tap_series.csv (the
analysis's per-replica per-tap series) and summary.json this script measures,
per Gamma point and quantity (phi, psi6, the in-arch fraction):

  * the equilibration time t_eq [taps]: where the replica-averaged series stops
    drifting, by the marginal standard error rule (MSER; White 1997,
    Simulation 69: 323): the truncation d that minimises
    sum_{t >= d} (x_t - mean_d)^2 / (n - d)^2 over d <= n / 2, rounded up to 5 taps;
  * after t_eq: the per-tap standard deviation sigma, the integrated
    autocorrelation time tau_int [taps] (Sokal window, c = 5, as
    src/stats tap_series does), and the spread of the replica means sd_b;
  * the part of the spread between replicas that more taps cannot remove,
    sigma_inf^2 = max(0, sd_b^2 - 2 tau sigma^2 / n) (a deposit memory longer
    than the pilot), and the rank-normalised split-R-hat of the post-t_eq taps
    is left to the analysis (analysis.json, convergence).

It then predicts the standard error of a point's mean for M replicas of R
recorded taps after D discarded ones, sem^2 = sigma_inf^2 / M + 2 tau sigma^2 / (M R),
and prints the replicas x taps needed to resolve a difference `delta` between two
points at 2 standard errors of the difference (2 sqrt(2) sem < delta), with the
cost in CPU-hours from the pilot's own settle steps and throughput.

Usage: tools/study_design.py PILOT_DIR [PILOT_DIR ...] [--delta 0.003] [--markdown]
"""
import argparse
import csv
import json
import math
import os
import sys

QUANTITIES = ("phi", "psi6", "in_arch_fraction")
SOKAL_C = 5.0


def finished_chains(run_dir):
    """(gamma, replica, rows of taps.csv) of every finished chain of a run, in
    summary order. A running chain is left out: its table is still growing."""
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    for p in summary["points"]:
        for r in p["replicas"]:
            path = os.path.join(run_dir, r["directory"], "taps.csv")
            if r.get("status") != "done" or not os.path.exists(path):
                continue
            with open(path, newline="") as f:
                yield float(p["gamma"]), int(r["replica"]), list(csv.DictReader(f))


def read_chain_tables(run_dir):
    """{gamma: {replica: {quantity: [...]}}} from every chain's own taps.csv (recorded taps).

    For a pilot that is still running (no analysis yet): phi and psi6 only, the
    in-arch fraction needs the analysis. Only finished chains are read, since
    design() cuts a point's chains to the shortest.
    """
    out = {}
    for gamma, replica, table in finished_chains(run_dir):
        rows = [x for x in table if x["recorded"] == "1"]
        if len(rows) < 10:
            continue
        out.setdefault(gamma, {})[replica] = {q: [float(x[q]) for x in rows] for q in ("phi", "psi6")}
    return out


def read_tap_series(run_dir):
    """{gamma: {replica: {quantity: [values per tap]}}} from tap_series.csv,
    or from the chains' taps.csv if the run has no analysis yet."""
    out = {}
    if not os.path.exists(os.path.join(run_dir, "tap_series.csv")):
        return read_chain_tables(run_dir)
    with open(os.path.join(run_dir, "tap_series.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if int(row["taps_per_entry"]) != 1:
                sys.exit(f"{run_dir}: tap_series.csv holds block means (taps_per_entry > 1): "
                         "analyse the pilot with --series-capacity above its taps")
            g, r = float(row["gamma"]), int(row["replica"])
            chain = out.setdefault(g, {}).setdefault(r, {q: [] for q in QUANTITIES})
            for q in QUANTITIES:
                chain[q].append(float(row[q]))
    return out


def mean(x):
    return sum(x) / len(x)


def variance(x):
    m = mean(x)
    return sum((v - m) ** 2 for v in x) / (len(x) - 1)


def mser_truncation(x, step=5):
    """The MSER truncation point of series x, rounded up to a multiple of `step`."""
    n = len(x)
    best, best_d = math.inf, 0
    for d in range(0, n // 2 + 1):
        tail = x[d:]
        m = mean(tail)
        stat = sum((v - m) ** 2 for v in tail) / (len(tail) ** 2)
        if stat < best:
            best, best_d = stat, d
    return int(math.ceil(best_d / step) * step)


def tau_int(x):
    """Integrated autocorrelation time with Sokal's window (c = 5), >= 1/2."""
    n = len(x)
    if n < 3:
        return 0.5
    m = mean(x)
    c0 = sum((v - m) ** 2 for v in x) / n
    if c0 <= 0:
        return 0.5
    tau = 0.5
    for t in range(1, n):
        ct = sum((x[k] - m) * (x[k + t] - m) for k in range(n - t)) / n
        tau += ct / c0
        if t >= SOKAL_C * tau:
            break
    return max(tau, 0.5)


def cost_per_tap(run_dir):
    """(CPU seconds per settled tap, steps per tap, grains) from the run's chains."""
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    seconds, taps, steps = 0.0, 0, 0
    grains = None
    with open(os.path.join(run_dir, "scenario.resolved.json")) as f:
        grains = json.load(f)["system"]["grains"]
    for p in summary["points"]:
        for r in p["replicas"]:
            seconds += r.get("wall_seconds", 0.0)
            taps += r.get("taps_settled", 0)
            path = os.path.join(run_dir, r["directory"], "taps.csv")
            if os.path.exists(path):
                with open(path, newline="") as f:
                    rows = list(csv.DictReader(f))
                steps += sum(int(x["settle_steps"]) for x in rows[1:])  # the taps, not the deposition
    return seconds / max(taps, 1), steps / max(taps - len(summary["points"]), 1), grains


def design(run_dir, delta):
    series = read_tap_series(run_dir)
    sec_per_tap, steps_per_tap, grains = cost_per_tap(run_dir)
    rows = []
    for g in sorted(series):
        chains = series[g]
        m = len(chains)
        for q in [q for q in QUANTITIES if q in next(iter(chains.values()))]:
            traces = [chains[r][q] for r in sorted(chains)]
            n_all = min(len(t) for t in traces)
            averaged = [mean([t[k] for t in traces]) for k in range(n_all)]
            t_eq = mser_truncation(averaged)
            post = [t[t_eq:n_all] for t in traces]
            n = len(post[0])
            sigma2 = mean([variance(t) for t in post])
            tau = mean([tau_int(t) for t in post])
            means = [mean(t) for t in post]
            sd_b2 = variance(means) if m > 1 else float("nan")
            inf2 = max(0.0, sd_b2 - 2 * tau * sigma2 / n) if m > 1 else float("nan")
            # MSER searches d <= n/2: a truncation at that bound means the
            # averaged series was still drifting over the pilot's first half.
            at_bound = t_eq >= 5 * (n_all // 2 // 5)
            rows.append(dict(gamma=g, quantity=q, replicas=m, taps=n_all, t_eq=t_eq, at_bound=at_bound,
                             sigma=math.sqrt(sigma2),
                             tau=tau, sd_between=math.sqrt(sd_b2) if m > 1 else float("nan"),
                             sigma_inf=math.sqrt(inf2) if m > 1 else float("nan")))
    return rows, sec_per_tap, steps_per_tap, grains


def sem(row, m, r):
    inf2 = row["sigma_inf"] ** 2 if math.isfinite(row["sigma_inf"]) else 0.0
    return math.sqrt(inf2 / m + 2 * row["tau"] * row["sigma"] ** 2 / (m * r))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--delta", type=float, default=0.003, help="difference in phi to resolve between two points")
    ap.add_argument("--design", default="6,50", help="M,R of the chosen design, for its resolvable delta and cost")
    ap.add_argument("--discard", type=int, default=100, help="discarded taps per chain of the chosen design")
    ap.add_argument("--throughput", type=float, default=3.3e7,
                    help="particle-steps per CPU second on an idle core (docs/performance.md), for the CPU "
                         "cost from the pilot's steps: its wall seconds are inflated on a loaded machine")
    args = ap.parse_args()
    for d in args.dirs:
        rows, sec, steps, grains = design(d, args.delta)
        print(f"## {d}: N = {grains}, {steps:.3g} steps per tap = {steps * grains / args.throughput:.2f} CPU s "
              f"at {args.throughput:.3g} particle-steps/s ({sec:.2f} wall s per tap in the pilot's own sessions)\n")
        print("| Gamma | quantity | M | taps | t_eq (MSER) | sigma per tap | tau_int | sd of replica means | sigma_inf |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            t_eq = f"{r['t_eq']} (bound: not steady)" if r["at_bound"] else f"{r['t_eq']}"
            print(f"| {r['gamma']:g} | {r['quantity']} | {r['replicas']} | {r['taps']} | {t_eq} | "
                  f"{r['sigma']:.4g} | {r['tau']:.3g} | {r['sd_between']:.3g} | {r['sigma_inf']:.3g} |")
        print()
        phi = [r for r in rows if r["quantity"] == "phi"]
        print(f"Predicted 2 sqrt(2) sem of phi (the difference two points must exceed, delta = {args.delta}):\n")
        print("| Gamma | " + " | ".join(f"M={m}, R={rr}" for m in (3, 4, 6) for rr in (100, 200, 400)) + " |")
        print("|---|" + "---|" * 9)
        for r in phi:
            print(f"| {r['gamma']:g} | " + " | ".join(f"{2 * math.sqrt(2) * sem(r, m, rr):.4f}"
                                                    for m in (3, 4, 6) for rr in (100, 200, 400)) + " |")
        print()
        dm, dr = (int(v) for v in args.design.split(","))
        cpu_chain_h = (1 + args.discard + dr) * steps * grains / args.throughput / 3600
        print(f"Replicas needed for delta = {args.delta} (2 sqrt(2) sem < delta) with R = {dr} recorded taps, "
              f"and the smallest delta the design M = {dm}, R = {dr} resolves "
              f"({cpu_chain_h:.2f} CPU-h per chain of 1 + {args.discard} + {dr} taps):\n")
        print("| Gamma | replicas needed | CPU-h for them | resolvable delta at the design |")
        print("|---|---|---|---|")
        for r in phi:
            var1 = (r["sigma_inf"] ** 2 if math.isfinite(r["sigma_inf"]) else 0.0) + 2 * r["tau"] * r["sigma"] ** 2 / dr
            need = math.ceil(8 * var1 / args.delta ** 2)
            print(f"| {r['gamma']:g} | {need} | {need * cpu_chain_h:.0f} | {2 * math.sqrt(2) * sem(r, dm, dr):.4f} |")
        print()


if __name__ == "__main__":
    main()
