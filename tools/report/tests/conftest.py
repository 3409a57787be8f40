"""Shared helpers of the report's tests: a fixture analysis file as a run
directory, and one claim of it by key."""
import os
import shutil
import sys

import pytest

sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import report_env  # noqa: E402,F401  (numpy's kernels pinned before numpy loads, as in the scripts)

FIXTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fixtures")


@pytest.fixture
def run_of(tmp_path):
    """run_of("steady_in_range") -> RunData of tests/fixtures/steady_in_range.json as analysis.json."""
    from arches_report.run_data import RunData

    def make(name):
        d = tmp_path / name
        d.mkdir()
        shutil.copy(os.path.join(FIXTURES, name + ".json"), d / "analysis.json")
        return RunData(str(d))
    return make


def claim(run, key, bounds=False):
    """The Claim of spec `key` for `run` (claims or, bounds=True, the bounds table)."""
    from arches_report import evaluation
    found = [c for c in (evaluation.evaluate_bounds(run) if bounds else evaluation.evaluate(run))
             if c.spec.key == key]
    assert found, "no claim %r" % key
    return found[0]
