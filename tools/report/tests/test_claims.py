"""The verdict rules on hand-written analysis files (tests/fixtures/*.json):
each test asserts the verdict and a number of the reason."""
import os
import statistics

import pytest

from conftest import claim

from arches_report import claims, evaluation, verdicts


def test_steady_point_inside_the_range_is_reproduced(run_of):
    c = claim(run_of("steady_in_range"), "msc_fn_excess")
    assert c.verdict == verdicts.REPRODUCED
    assert "+50.5 %" in c.number          # 1.505 / 1.0 - 1, read from slab_means
    assert "t_3 = 3.18" in c.reason       # M = 4 replicas: Student-t with 3 dof
    assert "[35, 65] %" in c.reason


def test_large_replica_spread_is_not_resolved_with_the_numbers(run_of):
    c = claim(run_of("large_spread"), "msc_fn_excess")
    assert c.verdict == verdicts.NOT_RESOLVED
    # The replicas' own ratios are +20, +90, +30, +60 %: their sd is the error.
    sd = statistics.stdev([0.2, 0.9, 0.3, 0.6])
    assert "between-replica sd %.1f %%" % (100 * sd) in c.reason
    assert "wider than the range [35, 65] %" in c.reason
    assert c.cause == verdicts.ERRORS


def test_clearly_outside_is_not_reproduced(run_of):
    c = claim(run_of("outside"), "msc_fn_excess")
    assert c.verdict == verdicts.NOT_REPRODUCED
    assert "+10.0 %" in c.number
    assert "outside the range [35, 65] %" in c.reason


def test_non_steady_point_is_not_resolved_naming_rhat(run_of):
    # Read at every steady point, but only Gamma = 4.93, which is not steady, has the forces.
    c = claim(run_of("not_steady"), "msc_fn_excess")
    assert c.verdict == verdicts.NOT_RESOLVED
    assert "Γ = 4.93 not steady" in c.reason
    assert "R-hat of phi 1.31 >= 1.05" in c.reason
    assert "+50.0 %" in c.number                       # the number is still shown


def test_every_point_claim_leaves_out_the_non_steady_point(run_of):
    c = claim(run_of("not_steady"), "largest_arch")
    # The 12-grain arch is at the non-steady point: judged on the other two.
    assert c.verdict == verdicts.REPRODUCED
    assert "largest arch: 8 grains" in c.number
    assert "judged on 2 of 3 points" in c.reason and "R-hat of phi 1.31" in c.reason


def test_a_sweep_claim_needs_every_point_steady(run_of):
    c = claim(run_of("not_steady"), "phi_minimum")
    assert c.verdict == verdicts.NOT_RESOLVED
    assert "R-hat of phi 1.31 >= 1.05" in c.reason


def test_single_replica_never_gives_a_decided_verdict(run_of):
    run = run_of("single_replica")
    every = evaluation.evaluate(run) + evaluation.evaluate_bounds(run)
    assert len(every) >= 20
    decided = [(c.spec.key, c.verdict) for c in every if c.verdict != verdicts.NOT_RESOLVED]
    assert decided == []
    c = claim(run, "msc_fn_excess")
    assert "M = 1" in c.reason and "lower bound" in c.reason
    assert "+50.0 %" in c.number


def test_in_all_packings_is_judged_on_the_per_packing_maximum(run_of):
    run = run_of("all_packings")
    fabric = claim(run, "fabric_bound")
    # Means of 2 % would pass; one packing at 7 % does not.
    assert fabric.verdict == verdicts.NOT_REPRODUCED
    assert "7.0 %" in fabric.reason and "Γ = 4.93" in fabric.reason
    assert "noise floor 3.0 %" in fabric.reason
    pile = claim(run, "sxz_bound")
    assert pile.verdict == verdicts.REPRODUCED      # |min| = 0.6 % < 1 %
    assert "0.6 %" in pile.reason
    slab = claim(run, "sxz_slab_bound", bounds=True)
    assert slab.verdict == verdicts.NOT_REPRODUCED  # mean 0.1 %, one packing 2 %
    assert "2.0 %" in slab.reason


def test_steady_run_fabric_and_shear_bounds(run_of):
    run = run_of("steady_in_range")
    assert claim(run, "fabric_bound").verdict == verdicts.REPRODUCED   # max 4 % over a 2 % floor
    c = claim(run, "sxz_bound")
    assert c.verdict == verdicts.NOT_REPRODUCED                          # mean 0.1 %, one packing at 3 %
    assert "3.0 %" in c.reason


def test_noise_floor_above_the_bound_is_not_resolved(run_of):
    c = claim(run_of("all_packings"), "fabric_walls_bound", bounds=True)
    assert c.verdict == verdicts.NOT_RESOLVED
    assert "noise floor √(π/(4 N_c)) = 6.0 %" in c.reason


def test_interior_minimum_read_from_analysis(run_of):
    c = claim(run_of("steady_in_range"), "phi_minimum")
    assert c.verdict == verdicts.REPRODUCED
    assert "99.0 %" in c.reason                 # gamma_min.interior_fraction, not recomputed


def test_gamma_min_against_the_paper(run_of):
    c = claim(run_of("steady_in_range"), "gamma_min_paper")
    # 4.9 ± 1.96 x 0.2 against 4.93 ± 15 %: [4.51, 5.29] / 4.93 inside [0.87, 1.15].
    assert c.verdict == verdicts.REPRODUCED
    assert "Γ_min = 4.90 ± 0.20" in c.number


def test_missing_numbers_are_not_resolved_not_guessed(run_of):
    c = claim(run_of("outside"), "nonmsc_fn_exponential")
    assert c.verdict == verdicts.NOT_RESOLVED
    assert c.reason.startswith("not available")


def test_every_spec_names_a_reader_and_a_rule():
    for s in claims.SPECS + claims.BOUND_SPECS:
        assert s.rule in verdicts.RULES, s.key
        assert s.reader[0] in evaluation.READERS, s.key
    keys = [s.key for s in claims.SPECS + claims.BOUND_SPECS]
    assert len(keys) == len(set(keys))


@pytest.mark.parametrize("rule,why", [
    ("each-replica-stationary", "replica 2: phi drifts by 4.1 sigma (slope 3.6 sigma)"),
    ("ensemble-stationary", "the replicas' phi changes by 0.006 over the window (t = 2.1, bound 9.2, "
                            "the mean's sem 0.0044)"),
    ("ensemble-no-resolved-drift", "the replicas' phi changes by 0.006 over the window (t = 4.1, bound 9.2, "
                                   "resolved beyond t = 3.182 and above the mean's sem 0.0044)")])
def test_drift_rules_quote_the_drift_not_rhat(tmp_path, rule, why):
    """Under the drift rules a point fails on a drift, not on R-hat: the reason
    quotes the drift, even when an R-hat is above its bound."""
    import json
    from arches_report.run_data import RunData
    from conftest import FIXTURES
    data = json.load(open(os.path.join(FIXTURES, "not_steady.json")))
    data["parameters"]["convergence"]["rule"] = rule
    for p in data["points"]:
        p["convergence"]["rule"] = rule
    bad = next(p for p in data["points"] if p["gamma"] == 4.93)
    bad["convergence"]["reason"] = why
    d = tmp_path / "rule"
    d.mkdir()
    (d / "analysis.json").write_text(json.dumps(data))
    c = claim(RunData(str(d)), "phi_minimum")
    assert c.verdict == verdicts.NOT_RESOLVED
    assert why in c.reason
    assert "R-hat" not in c.reason


def test_a_claim_held_back_by_a_point_carries_the_rule_on_its_number_alone(run_of):
    # The only point with the forces, Gamma = 4.93, is not steady, so no verdict; the number
    # (+50.0 %, M = 4) reads as inside [35, 65] %.
    c = claim(run_of("not_steady"), "msc_fn_excess")
    assert c.verdict == verdicts.NOT_RESOLVED and c.cause == verdicts.POINTS
    alone, why = c.alone
    assert alone == verdicts.REPRODUCED
    assert "[+48.3 %, +51.7 %]" in why and "t_3 = 3.18" in why   # M = 4: Student-t with 3 dof
    assert c.as_json()["on_number_alone"] == alone


def test_a_decided_claim_has_no_number_alone_reading(run_of):
    c = claim(run_of("steady_in_range"), "msc_fn_excess")
    assert c.verdict == verdicts.REPRODUCED and c.alone is None
    assert c.as_json()["on_number_alone"] is None


def test_several_points_that_cannot_carry_a_verdict_are_named_once_each():
    from arches_report.evidence import left_out
    steady = {"gamma": 3.0, "replicas": 4, "convergence": {"steady": True}}
    drifting = [{"gamma": g, "replicas": 4,
                 "convergence": {"steady": False, "rule": "ensemble-stationary",
                                 "reason": "the replicas' phi changes by %.1f; psi6 too" % g}} for g in (2.19, 4.93)]
    assert left_out([steady]) == ""
    one = left_out([steady, drifting[0]])
    assert one.startswith("point Γ = 2.19 not steady: the replicas' phi changes by 2.2")
    both = left_out([drifting[0], steady, drifting[1]])
    # The Γ of both, the first one's reason, and not the second one's words.
    assert both.startswith("2 points cannot carry a verdict (Γ = 2.19, 4.93;")
    assert "changes by 2.2" in both and "changes by 4.9" not in both


def test_an_interior_minimum_is_not_judged_on_fewer_than_three_points(tmp_path):
    import json
    from arches_report.run_data import RunData
    a = json.load(open(os.path.join(os.path.dirname(__file__), "fixtures", "steady_in_range.json")))
    a["points"] = a["points"][:2]
    a["gamma_min"]["interior_fraction"] = 0.0   # what a bootstrap of two points must give
    d = tmp_path / "two"
    d.mkdir()
    (d / "analysis.json").write_text(json.dumps(a))
    c = claim(RunData(str(d)), "phi_minimum")
    assert c.verdict == verdicts.NOT_RESOLVED
    assert "needs φ at 3 Γ points or more (the run has 2)" in c.reason


def _with_forces(tmp_path, name, msc_by_gamma):
    """steady_in_range with the slab's MSC/non-MSC normal forces at each point (non-MSC 1.0,
    MSC as given; replica means spread by ±0.01 around it, M = 4)."""
    import json
    from arches_report.run_data import RunData
    a = json.load(open(os.path.join(os.path.dirname(__file__), "fixtures", "steady_in_range.json")))
    ref = a["points"][1]["slab_means"]
    for p in a["points"]:
        m = msc_by_gamma[p["gamma"]]
        msc = dict(ref["msc_fn"], mean=m, replica_means=[m - 0.005, m + 0.015, m - 0.015, m + 0.005])
        p["slab_means"] = {"msc_fn": msc, "non_msc_fn": ref["non_msc_fn"]}
    d = tmp_path / name
    d.mkdir()
    (d / "analysis.json").write_text(json.dumps(a))
    return RunData(str(d))


def test_a_claim_over_the_sweep_is_judged_at_every_steady_point(tmp_path):
    # Fig. 4 plots the means against Gamma: "roughly 50 %" must hold at each point.
    run = _with_forces(tmp_path, "all_in", {2.19: 1.45, 4.93: 1.505, 15.39: 1.60})
    c = claim(run, "msc_fn_excess")
    assert c.verdict == verdicts.REPRODUCED
    assert c.number.startswith("from +45.0 %") and "to +60.0 %" in c.number and "(3 points)" in c.number
    assert "at all 3" in c.reason and "nearest an edge, at Γ = 15.39" in c.reason   # 65 - 60 < 45 - 35
    # One point at +20 %: the claim fails there, however well the others agree.
    run = _with_forces(tmp_path, "one_out", {2.19: 1.45, 4.93: 1.505, 15.39: 1.20})
    c = claim(run, "msc_fn_excess")
    assert c.verdict == verdicts.NOT_REPRODUCED
    assert "at Γ = 15.39" in c.reason and "outside the range [35, 65] %" in c.reason


def _with_profiles(tmp_path, name, shape_by_gamma):
    """steady_in_range with fig3a_fn_vs_depth.csv: 20 bins of 1 d at each point, <F_n> =
    depth (linear) or 10 - |depth - 10| (a tent: curved), bin errors 0.05 mg."""
    import shutil
    from arches_report.run_data import RunData
    d = tmp_path / name
    d.mkdir()
    shutil.copy(os.path.join(os.path.dirname(__file__), "fixtures", "steady_in_range.json"), d / "analysis.json")
    rows = ["gamma,depth,fn_mean,fn_sem,contacts"]
    for gamma, shape in shape_by_gamma.items():
        for k in range(20):
            z = k + 0.5
            fn = z if shape == "line" else 10.0 - abs(z - 10.0)
            rows.append("%g,%g,%.6f,0.05,100" % (gamma, z, fn))
    (d / "fig3a_fn_vs_depth.csv").write_text("\n".join(rows) + "\n")
    return RunData(str(d))


def test_the_depth_profile_is_judged_at_each_gamma_of_fig_3(tmp_path):
    # Fig. 3a shows the lowest Gamma, Gamma_min and the highest: linear at all three.
    c = claim(_with_profiles(tmp_path, "lines", {2.19: "line", 4.93: "line", 15.39: "line"}), "depth_linear")
    assert c.verdict == verdicts.REPRODUCED
    for g in ("2.19", "4.93", "15.39"):
        assert "at Γ = %s: R² = 1.000" % g in c.reason
    # Curved at the highest Gamma alone (R² < 0.9, residuals far beyond the bin errors): not reproduced there.
    c = claim(_with_profiles(tmp_path, "tent", {2.19: "line", 4.93: "line", 15.39: "tent"}), "depth_linear")
    assert c.verdict == verdicts.NOT_REPRODUCED
    assert "at Γ = 15.39: R² = " in c.reason and "curved" in c.reason


def test_a_bent_profile_between_the_thresholds_is_not_called_noise(run_of):
    # R² 0.92 (between 0.9 and 0.95) with residuals of 19 bin errors: not resolved, and the reason
    # must say the bend is beyond the noise, not "within the noise".
    from arches_report.claims import SPECS
    from arches_report.evidence import Evidence
    spec = next(s for s in SPECS if s.key == "depth_linear")
    ev = Evidence(value=0.92, extra={"slope": 0.76, "slope_se": 0.03, "fit_dof": 70, "rms": 19.0})
    verdict, reason = verdicts.line(ev, spec)
    assert verdict == verdicts.NOT_RESOLVED
    assert "bent beyond the noise" in reason and "within the noise" not in reason
    ev.extra["rms"] = 1.2
    verdict, reason = verdicts.line(ev, spec)
    assert verdict == verdicts.NOT_RESOLVED and "within the noise" in reason
