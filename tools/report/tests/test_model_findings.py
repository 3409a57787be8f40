"""The section "What the model says that the paper does not" on hand-made
analysis files whose answers are known: the numbers in its sentences are
computed from the data, not typed in."""
import json

from arches_report import model_findings
from arches_report.run_data import RunData


def _summary(means):
    m = sum(means) / len(means)
    sd = (sum((x - m) ** 2 for x in means) / (len(means) - 1)) ** 0.5
    return {"mean": m, "sem": sd / len(means) ** 0.5, "sd_between": sd, "replica_means": means,
            "replicas": len(means)}


def _point(gamma, grains, psi6, shift=0.0, side=1.4):
    # phi = 0.7 + 0.2 psi6 exactly, replica by replica.
    p = {"gamma": gamma, "grains": grains, "replicas": len(psi6), "convergence": {"steady": True},
         "psi6": _summary(psi6), "phi": _summary([0.7 + 0.2 * x + shift for x in psi6]),
         "crystalline_fraction": _summary([0.5, 0.6, 0.7]),
         "floor_normal": _summary([grains * 1.0] * 3),
         "left_wall_normal": _summary([grains * side, grains * side * 1.1, grains * side * 0.9]),
         "right_wall_normal": _summary([grains * side] * 3),
         "left_wall_shear": _summary([0.0, 1.0, -1.0]), "right_wall_shear": _summary([0.0, 1.0, -1.0]),
         "in_arch_fraction": _summary([0.30, 0.32, 0.34]),
         "in_arch_fraction_no_margin": _summary([0.45, 0.48, 0.51]),
         "in_arch_fraction_history_free": _summary([0.2, 0.2, 0.2]),
         "near_tied_fraction": _summary([0.3, 0.3, 0.3])}
    return p


def _run(tmp_path, name, points):
    d = tmp_path / name
    d.mkdir()
    (d / "analysis.json").write_text(json.dumps({"format": "arches-analysis", "version": 2, "points": points}))
    return RunData(str(d))


def test_findings_are_computed_from_the_data(tmp_path):
    small = _run(tmp_path, "n512", [_point(2.19, 512, [0.6, 0.7, 0.8]), _point(4.93, 512, [0.8, 0.85, 0.9])])
    _, text = model_findings.crystallization(small)
    assert "6 replicas" in text and "rises with" in text
    assert "dφ/dψ6 = 0.200" in text and "r = 1.00" in text
    _, text = model_findings.wall_loads(small)
    assert "1.400 ±" in text                       # (1.4 + 1.4) / 2 of the weight at both Gamma
    assert "the same within 2 sem" in text
    _, text = model_findings.near_tie(small)
    assert "0.32 of the grains" in text and "0.48, " in text   # equal ends print once
    assert "1.5 times as many" in text             # 0.48 / 0.32
    # The larger system: phi higher by 0.01 at 4.93, psi6 unchanged.
    large = _run(tmp_path, "n2048", [_point(4.93, 2048, [0.8, 0.85, 0.9], shift=0.01)])
    table, text = model_findings.sizes([small, large])
    assert "at the 1 Γ point both ran" in text
    assert table[1][0][1].startswith("0.0100 ±")
    _, single = model_findings.sizes([small])
    assert "Only one system size" in single


def test_a_run_of_one_point_is_described_as_one(tmp_path):
    one = _run(tmp_path, "n2048", [_point(2.19, 2048, [0.6, 0.7, 0.8])])
    _, text = model_findings.wall_loads(one)
    assert "1.400 ±" in text and "not available" not in text
    _, text = model_findings.crystallization(one)
    assert "its one Γ point" in text and "over the whole Γ range" not in text
    _, text = model_findings.near_tie(one)
    assert "0.32–0.32" not in text and "0.32 of the grains" in text


def test_a_point_that_is_not_steady_is_marked(tmp_path):
    p = _point(4.93, 512, [0.8, 0.85, 0.9])
    p["convergence"]["steady"] = False
    table, _ = model_findings.crystallization(_run(tmp_path, "r", [p, _point(2.19, 512, [0.6, 0.7, 0.8])]))
    assert [row[0] for row in table[1]] == ["2.19", "4.93†"]


def test_species_section_only_for_a_polydisperse_run(tmp_path):
    p = _point(2.19, 512, [0.6, 0.7, 0.8])
    assert model_findings.species(_run(tmp_path, "mono", [p])) == (None, None)
    q = dict(p, in_arch_fraction_large=_summary([0.2, 0.3, 0.4]), in_arch_fraction_small=_summary([0.3, 0.4, 0.5]),
             psi6_large=_summary([0.5, 0.5, 0.5]), psi6_small=_summary([0.4, 0.4, 0.4]),
             mixing_index=_summary([0.9, 1.0, 1.1]))
    table, text = model_findings.species(_run(tmp_path, "poly", [q]))
    assert table[1][0][4].startswith("0.300 ±")
    assert "is 1.00." in text                  # one value prints once, not as 1.00–1.00


def test_the_report_states_the_reduced_grid_of_the_larger_system(tmp_path):
    from arches_report.document import grid_choice
    small = _run(tmp_path, "s", [_point(g, 512, [0.6, 0.7, 0.8]) for g in (2.19, 3.0, 4.93, 6.59, 15.39)])
    large = _run(tmp_path, "l", [_point(g, 2048, [0.6, 0.7, 0.8]) for g in (2.19, 6.59, 15.39)])
    text = grid_choice([large, small])
    assert "N = 2048 ran 3 of the 5 Γ points of N = 512 (Γ = 2.19, 6.59, 15.39)" in text
    assert grid_choice([small]) is None


def test_species_pdf_figure_only_for_a_polydisperse_run(tmp_path):
    from arches_report import population_figures, style
    style.setup()
    mono = _run(tmp_path, "m", [_point(4.93, 512, [0.6, 0.7, 0.8])])
    assert population_figures.draw_species_pdfs([mono], str(tmp_path), ["png"]) is None
    poly = _run(tmp_path, "p", [_point(4.93, 512, [0.6, 0.7, 0.8])])
    rows = ["gamma,population,x,force,pdf_x,pdf_force,count"]
    for pop in ("fn_small_small", "fn_small_large", "fn_large_large"):
        rows += ["4.93,%s,%g,%g,%g,%g,10" % (pop, x, x, 1.0 / (1 + x), 1.0 / (1 + x)) for x in (0.5, 1.5, 2.5)]
    (tmp_path / "p" / "fn_pdfs_by_species.csv").write_text("\n".join(rows) + "\n")
    files = population_figures.draw_species_pdfs([RunData(str(tmp_path / "p"))], str(tmp_path), ["png"])
    assert files == ["fn_pdfs_by_species.png"]


def test_the_drift_left_at_steady_points_is_combined_from_each_points_t(run_of):
    """Each steady point's t over M - 1 dof becomes a normal z; Stouffer's Z sums them."""
    import math
    from arches_report.model_findings import steady_drift
    from arches_report.student_t import normal_quantile, t_cdf
    run = run_of("steady_in_range")
    ts = [2.0, 1.0, -0.5]
    for p, t in zip(run.points, ts):
        p.setdefault("convergence", {})["steady"] = True
        p["convergence"]["ensemble_drift"] = {"phi": {"change": 0.001 * t, "change_sem": 0.001, "t": t,
                                                      "replicas": 4}}
    table, text = steady_drift(run)
    zs = [normal_quantile(t_cdf(t, 3)) for t in ts]
    assert abs(zs[0] - 1.478) < 0.005             # t = 2 with 3 dof: one-sided p = 0.0697 (tables), z = 1.478
    assert "upward at 2 of them" in text
    assert "Z = Σz/√n = %.1f over all of them" % (sum(zs) / math.sqrt(3)) in text
    assert len(table[1]) == 3
    # A point that is not steady is not in it.
    run.points[0]["convergence"]["steady"] = False
    table, text = steady_drift(run)
    assert len(table[1]) == 2
