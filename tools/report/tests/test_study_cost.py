"""tools/study_cost.py on a hand-made run directory: the steps per tap come from
taps.csv without the deposition's row, the CPU seconds per tap from summary.json's
cpu_seconds over done chains only, and the throughput counts every step of a chain."""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
import study_cost  # noqa: E402  (tools/study_cost.py)


def _chain(root, directory, rows):
    d = os.path.join(root, directory)
    os.makedirs(d)
    with open(os.path.join(d, "taps.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["tap", "recorded", "capped", "start_step", "settle_steps"])
        for r in rows:
            w.writerow(r)


def test_cost_per_tap_and_throughput(tmp_path, capsys):
    root = str(tmp_path)
    # Chain A: deposition 1000 steps, then two taps of 200 and 400 steps; 3.0 CPU s.
    _chain(root, "point_000/replica_000", [(0, 0, 0, 0, 1000), (1, 0, 0, 1000, 200), (2, 1, 0, 1200, 400)])
    # Chain B (running, cpu counted so far): its taps count, its CPU does not.
    _chain(root, "point_000/replica_001", [(0, 0, 0, 0, 900), (1, 0, 0, 900, 300)])
    summary = {"points": [{"gamma": 4.93, "replicas": [
        {"directory": "point_000/replica_000", "status": "done", "cpu_seconds": 3.0},
        {"directory": "point_000/replica_001", "status": "running", "cpu_seconds": 1.0},
        {"directory": "point_000/replica_002", "status": "other shard", "cpu_seconds": None}]}]}
    with open(os.path.join(root, "summary.json"), "w") as f:
        json.dump(summary, f)
    assert study_cost.main([root, "--grains", "10", "--design", "1,2,3"]) == 0
    out = capsys.readouterr().out
    # 3 taps of 200, 400, 300 steps: 300 per tap; chain A: 3.0 CPU s / 2 taps = 1.50;
    # 10 grains x 1600 steps / 3.0 s = 5.33e+03 particle-steps per CPU s.
    assert "| 4.93 | 2 (1) | 3 | 300 | 1.50 (1) | 5.33e+03 |" in out, out
    # 1 point x 2 replicas x 3 taps at 1.5 CPU s: 9 CPU s = 0.0025 CPU-h.
    assert "at 1.50 CPU s per tap: 0.0025 CPU-hours" in out, out
