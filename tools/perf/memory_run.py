#!/usr/bin/python3
"""Memory and cost-per-tap harness for `arches run` (issue 6, docs/performance.md).

Runs one `arches run` (one job) and samples, every --interval seconds, the process's resident set size
(VmRSS) and peak (VmHWM) from /proc/PID/status, its CPU time (utime + stime from /proc/PID/stat), the
load average and the number of settled taps (rows of point_000/taps.csv with tap >= 1). Writes

  OUT/samples.csv   wall_s, taps_done, rss_kB, hwm_kB, cpu_s, load1
  OUT/cost.json     per-tap cost: settle steps per tap (mean / median / max), wall and CPU seconds per tap,
                    particle-steps per CPU second, RSS start / min / max / end and its slope per 100 taps
  OUT/run/          the run's own outputs (taps.csv, configurations.bin, summary.json, ...)

Usage (docs/performance.md has the exact commands):
  tools/perf/memory_run.py --arches build-mem/bin/arches --scenario scenarios/perf_memory_n512.json \
      --out /work/perfruns/mem-n512
  tools/perf/memory_run.py --summarize /work/perfruns/mem-n512     # recompute cost.json (also of a partial run)

Extra `--set key=value` arguments are passed to `arches run` (e.g. for the N = 2048 cost run).
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")  # /proc/PID/stat times are in clock ticks


def read_status_kB(pid):
    """VmRSS and VmHWM of pid in kB (None if the process is gone)."""
    rss = hwm = None
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    rss = int(line.split()[1])
                elif line.startswith("VmHWM:"):
                    hwm = int(line.split()[1])
    except (FileNotFoundError, ProcessLookupError):
        return None, None
    return rss, hwm


def read_cpu_seconds(pid):
    """utime + stime of pid (all threads) in seconds, None if gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            text = f.read()
    except (FileNotFoundError, ProcessLookupError):
        return None
    fields = text[text.rindex(")") + 2:].split()  # after "pid (comm) "; field 3 of stat is fields[0]
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS  # stat fields 14 and 15


def read_load1():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def read_taps(run_dir):
    """Rows of point_000/taps.csv as dicts (complete lines only: the file is appended while we read)."""
    path = os.path.join(run_dir, "point_000", "taps.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        text = f.read()
    lines = text.split("\n")
    if not text.endswith("\n"):
        lines = lines[:-1]  # a row being written
    lines = [l for l in lines if l]
    if len(lines) < 2:
        return []
    return list(csv.DictReader(lines))


def taps_done(rows):
    return sum(1 for r in rows if int(r["tap"]) >= 1)


def run(args):
    os.makedirs(args.out, exist_ok=False)
    run_dir = os.path.join(args.out, "run")
    cmd = [args.arches, "run", args.scenario, "--out", run_dir, "--jobs", "1", "--quiet"]
    for s in args.set or []:
        cmd += ["--set", s]
    if args.no_analysis:
        cmd.append("--no-analysis")
    with open(os.path.join(args.out, "command.txt"), "w") as f:
        f.write(f"nice -n {args.nice} " + " ".join(cmd) + "\n")
    stderr = open(os.path.join(args.out, "arches.stderr"), "w")
    proc = subprocess.Popen(cmd, stderr=stderr, stdout=stderr, preexec_fn=lambda: os.nice(args.nice))
    t0 = time.monotonic()
    samples_path = os.path.join(args.out, "samples.csv")
    rusage = None
    status = None
    stopped = False
    with open(samples_path, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["wall_s", "taps_done", "rss_kB", "hwm_kB", "cpu_s", "load1"])
        while True:
            pid, status, rusage = os.wait4(proc.pid, os.WNOHANG)
            if pid == proc.pid:
                break
            if args.max_wall and time.monotonic() - t0 > args.max_wall and not stopped:
                proc.terminate()  # a partial run: cost.json is then computed from the samples
                stopped = True
            rss, hwm = read_status_kB(proc.pid)
            cpu = read_cpu_seconds(proc.pid)
            if rss is not None:
                w.writerow([f"{time.monotonic() - t0:.1f}", taps_done(read_taps(run_dir)), rss, hwm,
                            f"{cpu:.2f}", read_load1()])
                out.flush()
            time.sleep(args.interval)
    wall = time.monotonic() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    end = {"exit_code": proc.returncode, "wall_s": wall,
           "cpu_s": rusage.ru_utime + rusage.ru_stime, "max_rss_kB": rusage.ru_maxrss}
    with open(os.path.join(args.out, "end.json"), "w") as f:
        json.dump(end, f, indent=2)
    summarize(args.out)
    return proc.returncode


def slope_per_100_taps(points):
    """Least-squares slope of RSS [kB] against taps done, per 100 taps."""
    if len(points) < 2:
        return None
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        return None
    return 100 * sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def summarize(out_dir):
    run_dir = os.path.join(out_dir, "run")
    rows = read_taps(run_dir)
    with open(os.path.join(out_dir, "samples.csv")) as f:
        samples = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    end = None
    end_path = os.path.join(out_dir, "end.json")
    if os.path.exists(end_path):
        with open(end_path) as f:
            end = json.load(f)
    with open(os.path.join(run_dir, "scenario.resolved.json")) as f:
        scenario = json.load(f)
    n = scenario["system"]["grains"]
    dt = scenario["system"].get("dt", 1e-4)

    taps = [r for r in rows if int(r["tap"]) >= 1]
    deposition = [r for r in rows if int(r["tap"]) == 0]
    settle = [int(r["settle_steps"]) for r in taps]
    tap_steps = sum(settle)
    all_steps = tap_steps + sum(int(r["settle_steps"]) for r in deposition)

    # CPU and wall time: the last sample (or the process's rusage at exit) covers deposition + taps done
    # + output; the share of the taps is their share of the integration steps (the deposition is 2.5e5
    # steps at N = 512, ~1.5 taps' worth, and is not a tap).
    if end is not None and end["exit_code"] == 0:
        cpu_s, wall_s, complete = end["cpu_s"], end["wall_s"], True
    else:
        # partial run (still running or killed): count up to the first sample that saw the last tap count,
        # so at most one sampling period of the next tap is in the times
        k = int(samples[-1]["taps_done"])
        first = next(s for s in samples if int(s["taps_done"]) == k)
        cpu_s, wall_s, complete = first["cpu_s"], first["wall_s"], False
        settle = settle[:k]
        all_steps = sum(settle) + sum(int(r["settle_steps"]) for r in deposition)
        tap_steps = sum(settle)
    tap_share = tap_steps / all_steps if all_steps else 0.0

    rss_by_tap = [(s["taps_done"], s["rss_kB"]) for s in samples if s["taps_done"] >= 1]
    rss_all = [s["rss_kB"] for s in samples]
    result = {
        "grains": n,
        "gamma": scenario["protocol"]["gamma"],
        "complete": complete,
        "taps_done": len(settle),
        "settle_steps_per_tap": {
            "mean": statistics.fmean(settle) if settle else None,
            "median": statistics.median(settle) if settle else None,
            "max": max(settle) if settle else None,
            "min": min(settle) if settle else None,
        },
        "deposition_steps": int(deposition[0]["settle_steps"]) if deposition else None,
        "capped_taps": sum(int(r["capped"]) for r in taps[:len(settle)]),
        "wall_s_total": wall_s,
        "cpu_s_total": cpu_s,
        "wall_s_per_tap": wall_s * tap_share / len(settle) if settle else None,
        "cpu_s_per_tap": cpu_s * tap_share / len(settle) if settle else None,
        "particle_steps_per_cpu_s": n * all_steps / cpu_s if cpu_s else None,
        "particle_steps_per_wall_s": n * all_steps / wall_s if wall_s else None,
        "load1_mean": statistics.fmean(s["load1"] for s in samples) if samples else None,
        "rss_kB": {
            "first_sample": rss_all[0] if rss_all else None,
            "after_tap_1": rss_by_tap[0][1] if rss_by_tap else None,
            "min_after_tap_1": min(r for _, r in rss_by_tap) if rss_by_tap else None,
            "max_after_tap_1": max(r for _, r in rss_by_tap) if rss_by_tap else None,
            "end": rss_all[-1] if rss_all else None,
            "hwm_end": samples[-1]["hwm_kB"] if samples else None,
            "slope_per_100_taps": slope_per_100_taps(rss_by_tap),
            "samples": len(samples),
        },
    }
    with open(os.path.join(out_dir, "cost.json"), "w") as f:
        json.dump(result, f, indent=2)
    json.dump(result, sys.stdout, indent=2)
    print()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--arches", default="build/bin/arches")
    p.add_argument("--scenario", default="scenarios/perf_memory_n512.json")
    p.add_argument("--out", help="new directory for the samples and the run (e.g. /work/perfruns/mem-n512)")
    p.add_argument("--interval", type=float, default=5.0, help="sampling period [s]")
    p.add_argument("--nice", type=int, default=5)
    p.add_argument("--max-wall", type=float, default=0.0,
                   help="stop the run (SIGTERM) after this many wall seconds; 0 = no limit")
    p.add_argument("--set", action="append", help="passed to arches run --set (repeatable)")
    p.add_argument("--no-analysis", action="store_true", help="pass --no-analysis (engine and outputs only)")
    p.add_argument("--summarize", metavar="OUT", help="only recompute OUT/cost.json from OUT's files")
    args = p.parse_args()
    if args.summarize:
        summarize(args.summarize)
        return 0
    if not args.out:
        p.error("--out is required")
    return run(args)


if __name__ == "__main__":
    sys.exit(main())
