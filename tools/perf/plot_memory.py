#!/usr/bin/python3
"""Plot resident memory against taps from tools/perf/memory_run.py's samples.csv.

Usage: tools/perf/plot_memory.py OUT_DIR [more OUT_DIRs, each one curve] --png docs/img/memory_rss_1000taps.png
Each OUT_DIR's label is the run's scenario name plus "no analysis" when the command had --no-analysis.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(out_dir):
    with open(os.path.join(out_dir, "samples.csv")) as f:
        rows = [r for r in csv.DictReader(f)]
    taps = [int(r["taps_done"]) for r in rows]
    rss = [float(r["rss_kB"]) / 1024.0 for r in rows]  # MiB
    label = os.path.basename(os.path.normpath(out_dir))
    cmd_path = os.path.join(out_dir, "command.txt")
    if os.path.exists(cmd_path):
        with open(cmd_path) as f:
            cmd = f.read()
        label += " (analysis off)" if "--no-analysis" in cmd else " (analysis on)"
    return taps, rss, label


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("out_dirs", nargs="+")
    p.add_argument("--png", required=True)
    args = p.parse_args()
    fig, ax = plt.subplots(figsize=(6.0, 3.4), dpi=110)
    for d in args.out_dirs:
        taps, rss, label = load(d)
        ax.plot(taps, rss, ".", ms=2.5, label=label)
    ax.set_xlabel("taps settled")
    ax.set_ylabel("VmRSS [MiB]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("arches run, N = 512, Γ = 4.93: resident memory", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.png)


if __name__ == "__main__":
    main()
