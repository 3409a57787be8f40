"""tools/report/size_mix_figure.py on hand-made analyses: every run's means and sems are
the ones drawn, in each of the three panels, and the figure's bytes are the same on a
second rendering (numpy's kernels pinned, no dates in the file)."""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(os.path.dirname(HERE), "size_mix_figure.py")


def _run(root, name, grains, rows):
    d = os.path.join(root, name)
    os.makedirs(d)
    points = [{"gamma": g, "grains": grains, "replicas": 4,
               "phi": {"mean": phi, "sem": 0.001}, "psi6": {"mean": psi6, "sem": 0.002},
               "in_arch_fraction": {"mean": arch, "sem": 0.003}} for g, phi, psi6, arch in rows]
    with open(os.path.join(d, "analysis.json"), "w") as f:
        json.dump({"points": points}, f)
    return d


def test_the_figure_draws_each_runs_means_and_regenerates_byte_for_byte(tmp_path):
    from arches_report import size_mix
    mono = _run(str(tmp_path), "mono", 2048, [(2.19, 0.831, 0.70, 0.52), (15.39, 0.885, 0.93, 0.38)])
    mix = _run(str(tmp_path), "mix", 2048, [(2.19, 0.820, 0.47, 0.61), (15.39, 0.830, 0.48, 0.61)])
    files, plotted = size_mix.draw([mono], [mix], str(tmp_path), "a", ["png"])
    assert files == ["a.png"]
    assert sorted(plotted) == ["bidisperse, N = 2048", "monodisperse, N = 2048"]
    g, m, s = plotted["bidisperse, N = 2048"]["psi6"]
    assert list(g) == [2.19, 15.39] and list(m) == [0.47, 0.48] and list(s) == [0.002, 0.002]
    assert list(plotted["monodisperse, N = 2048"]["phi"][1]) == [0.831, 0.885]
    assert list(plotted["monodisperse, N = 2048"]["in_arch_fraction"][1]) == [0.52, 0.38]
    out = tmp_path / "cli"
    r = subprocess.run([sys.executable, TOOL, "--mono", mono, "--mix", mix, "--out", str(out), "--name", "a"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert r.returncode == 0, r.stdout
    assert (out / "a.png").read_bytes() == (tmp_path / "a.png").read_bytes()


def test_a_run_without_an_analysis_is_named(tmp_path):
    os.makedirs(tmp_path / "empty")
    r = subprocess.run([sys.executable, TOOL, "--mono", str(tmp_path / "empty"), "--mix", str(tmp_path / "empty"),
                        "--out", str(tmp_path / "o")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert r.returncode == 1
    assert "empty: no analysis.json (run `arches analyze` on it)" in r.stdout


def test_check_passes_on_its_own_rendering_and_fails_on_another(tmp_path):
    mono = _run(str(tmp_path), "mono", 512, [(2.19, 0.85, 0.79, 0.40), (4.93, 0.858, 0.83, 0.36)])
    mix = _run(str(tmp_path), "mix", 512, [(2.19, 0.815, 0.456, 0.572), (4.93, 0.8175, 0.458, 0.574)])
    args = [sys.executable, TOOL, "--mono", mono, "--mix", mix]
    assert subprocess.run(args + ["--out", str(tmp_path)], stdout=subprocess.PIPE).returncode == 0
    good = subprocess.run(args + ["--check", str(tmp_path / "size_mix.png")], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    assert good.returncode == 0, good.stdout
    other = _run(str(tmp_path), "other", 512, [(2.19, 0.816, 0.456, 0.572), (4.93, 0.8175, 0.458, 0.574)])
    bad = subprocess.run([sys.executable, TOOL, "--mono", mono, "--mix", other, "--check",
                          str(tmp_path / "size_mix.png")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert bad.returncode == 1
    assert "differs from the figure its inputs give now" in bad.stdout
