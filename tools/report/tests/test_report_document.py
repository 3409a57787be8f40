"""The whole report on a fixture directory (no figure CSVs): it renders, the
header states M, R-hat and the lower-bound caveat, and report.json carries
each verdict with its number."""
import json
import os

from conftest import FIXTURES

from arches_report.main import main


def _report(tmp_path, name):
    d = tmp_path / name
    d.mkdir()
    (d / "analysis.json").write_text(open(os.path.join(FIXTURES, name + ".json")).read())
    out = tmp_path / ("report_" + name)
    assert main([str(d), "--out", str(out), "--format", "png"]) == 0
    return (out / "report.md").read_text(), json.loads((out / "report.json").read_text())


def test_single_replica_report_states_the_caveat(tmp_path):
    md, manifest = _report(tmp_path, "single_replica")
    assert "M = 1 replica per Γ point" in md
    assert "only a lower bound" in md
    assert "3 of 3 points are steady" in md
    assert "0 of the" in md and "claims are decided" in md        # What this run can and cannot show
    assert {c["verdict"] for c in manifest["claims"]} == {"not resolved"}


def test_steady_report_header_and_manifest(tmp_path):
    md, manifest = _report(tmp_path, "steady_in_range")
    assert "M = 4 replicas per Γ point" in md
    assert "t = 3.18" in md
    assert "Largest R̂: 1.03" in md
    row = next(c for c in manifest["claims"] if c["key"] == "msc_fn_excess")
    assert row["verdict"] == "reproduced"
    assert abs(row["value"] - 0.505) < 1e-12
    assert row["dof"] == 3
    assert "What this run did not reproduce" in md


def test_run_summary_names_each_time_for_what_it_is(run_of):
    """summary.json's cpu_seconds (the chains' CPU clocks, summed) is quoted in CPU-hours;
    session_wall_seconds only as the last sitting's wall time, and not at all for a
    merged run (there it sums the shards' last sittings); without CPU time, the chains'
    wall clocks summed, under their own name."""
    from arches_report.document import run_summary
    run = run_of("steady_in_range")
    run.metadata = {"file": "summary.json", "session_wall_seconds": 7200.0, "cpu_seconds": 5400.0}
    line = run_summary(run)
    assert "wall time of the last sitting 2.00 h" in line and "CPU time 1.50 h" in line, line
    assert "chain time" not in line
    chains = {"points": [{"replicas": [{"wall_seconds": 3600.0}, {"wall_seconds": 1800.0}]},
                         {"replicas": [{"wall_seconds": 5400.0}]}]}
    run.metadata = dict(chains, file="summary.json", session_wall_seconds=7200.0, cpu_seconds=None,
                        merged_from=["a", "b"])
    line = run_summary(run)
    assert "CPU clocks" not in line and "last sitting" not in line, line
    assert "chain time 3.00 h" in line, line
    # One chain without its clock: no sum is quoted.
    chains["points"][1]["replicas"][0]["wall_seconds"] = None
    run.metadata = dict(chains, file="summary.json", cpu_seconds=None)
    assert "chain time" not in run_summary(run)
