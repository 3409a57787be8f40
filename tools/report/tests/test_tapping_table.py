"""tools/tapping_table.py on hand-made shards: each shard's analysis gives its Γ's row, the rows
come out in Γ order, the drifts are the chains' own (mean over the second half of the taps minus
the first, fourth quarter minus third, ± their sem over the replicas), a chain not done is left
out, and a Γ found in two analyses is an error."""
import json
import os
import subprocess
import sys

TOOL = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                    "tapping_table.py")


def _shard(root, name, gammas, k, chains):
    run = os.path.join(root, name)
    os.makedirs(run)
    with open(os.path.join(run, "scenario.resolved.json"), "w") as f:
        json.dump({"protocol": {"gamma": gammas}}, f)
    for r, (phis, done) in enumerate(chains):
        c = os.path.join(run, "point_%03d" % k, "replica_%03d" % r)
        os.makedirs(c)
        with open(os.path.join(c, "taps.csv"), "w") as f:
            f.write("tap,phi\n0,0.5\n" + "".join("%d,%r\n" % (t + 1, x) for t, x in enumerate(phis)))
        if done:
            open(os.path.join(c, "chain.json"), "w").write("{}")
    point = {"gamma": gammas[k], "replicas": sum(1 for _, d in chains if d),
             "phi": {"mean": 0.81, "sem": 0.001}, "psi6": {"mean": 0.46, "sem": 0.002},
             "in_arch_fraction": {"mean": 0.57, "sem": 0.003}, "in_arch_fraction_large": {"mean": 0.63, "sem": 0.01},
             "in_arch_fraction_small": {"mean": 0.52, "sem": 0.01}, "largest_arch": 9,
             "mixing_index": {"mean": 0.98}, "convergence": {"steady": k == 1}}
    with open(os.path.join(run, "analysis.json"), "w") as f:
        json.dump({"points": [point]}, f)
    return run


def _table(*args):
    return subprocess.run([sys.executable, TOOL] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)


def test_rows_of_shards_in_gamma_order_with_the_chains_own_drifts(tmp_path):
    g = [2.0, 5.0]
    # Γ = 5: two done chains, each rising by 0.004 from the first half to the second
    # (quarters of 2 taps: 0.80 0.80 | 0.80 0.80 | 0.804 0.804 | 0.804 0.804), the second by 0.005
    # (its last quarter 0.002 higher).
    up = [0.800, 0.800, 0.800, 0.800, 0.804, 0.804, 0.804, 0.804]
    up2 = [x + 0.002 * (i >= 6) for i, x in enumerate(up)]
    b = _shard(str(tmp_path), "s1", g, 1, [(up, True), (up2, True), ([0.7] * 8, False)])
    a = _shard(str(tmp_path), "s0", g, 0, [(up, True)])
    r = _table(b, a)
    assert r.returncode == 0, r.stdout
    rows = [l for l in r.stdout.splitlines() if l.startswith("| 2.00") or l.startswith("| 5.00")]
    assert rows[0].startswith("| 2.00 | 1 |") and rows[1].startswith("| 5.00 | 2 |")
    cells = [c.strip() for c in rows[1].split("|")]
    assert cells[4] == "+0.0045 ± 0.0005"  # (0.0040 + 0.0050) / 2; the chain not done is left out
    assert cells[5] == "+0.0010 ± 0.0010"
    assert cells[8:10] == ["0.630 ± 0.010", "0.520 ± 0.010"]
    assert cells[-2] == "yes"
    assert [c.strip() for c in rows[0].split("|")][4] == "+0.0040 (one chain)"  # no sem


def test_a_gamma_in_two_analyses_is_an_error(tmp_path):
    a = _shard(str(tmp_path), "s0", [2.0], 0, [([0.8] * 8, True)])
    b = _shard(str(tmp_path), "s1", [2.0], 0, [([0.8] * 8, True)])
    r = _table(a, b)
    assert r.returncode == 1
    assert "Gamma = 2 is in two analyses" in r.stdout, r.stdout
