"""tools/publish_results.py --progress on hand-made shard directories: the small
outputs of a run still going are copied (taps.csv, chain.json, summary.json,
scenario.resolved.json, point.json) with the checkpoints that resume it elsewhere
(checkpoint.discarded.bin always, checkpoint.bin while the chain is not done),
never configurations.bin; a second call replaces the run's copy as a whole and
leaves the rest of DEST alone; a directory that is not a run is refused before
anything is replaced. (That the copy resumes to the same bytes is
Resume.ARunCopiedWithoutItsLargeFilesGoesOnToTheSameBytes, tests/cli.)"""
import json
import os
import subprocess
import sys

TOOL = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                    "publish_results.py")


def _write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def _shard(root, name, taps):
    run = os.path.join(root, name)
    _write(os.path.join(run, "summary.json"), json.dumps({"status": "running", "taps": taps}))
    _write(os.path.join(run, "scenario.resolved.json"), "{}")
    chain = os.path.join(run, "point_000", "replica_000")
    _write(os.path.join(chain, "taps.csv"), "tap\n" + "".join("%d\n" % t for t in range(taps)))
    _write(os.path.join(chain, "checkpoint.bin"), "x" * 100)
    _write(os.path.join(chain, "configurations.bin"), "")
    return run


def _progress(dest, *runs):
    return subprocess.run([sys.executable, TOOL, "--progress", dest] + list(runs),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def test_progress_copies_the_small_outputs_and_replaces_them(tmp_path):
    root, dest = str(tmp_path / "study"), str(tmp_path / "docs")
    a = _shard(root, "study.shard_0", 3)
    b = _shard(root, "study.shard_1", 2)
    _write(os.path.join(dest, "README.md"), "kept")
    r = _progress(dest, a, b)
    assert r.returncode == 0, r.stdout
    chain = os.path.join(dest, "study.shard_0", "point_000", "replica_000")
    assert sorted(os.listdir(chain)) == ["checkpoint.bin", "taps.csv"]  # not done: its checkpoint goes
    assert sorted(os.listdir(os.path.join(dest, "study.shard_0"))) == ["point_000", "scenario.resolved.json",
                                                                      "summary.json"]
    # The shard goes on: its chain finishes (chain.json) and records more taps.
    _shard(root, "study.shard_0", 5)
    _write(os.path.join(a, "point_000", "replica_000", "chain.json"), "{}")
    _write(os.path.join(a, "point_000", "replica_000", "checkpoint.discarded.bin"), "y" * 50)
    stale = os.path.join(dest, "study.shard_0", "stale.txt")
    _write(stale, "from an earlier copy")
    r = _progress(dest, a)
    assert r.returncode == 0, r.stdout
    with open(os.path.join(chain, "taps.csv")) as f:
        assert f.read().count("\n") == 6  # header and 5 taps
    # Done: its final checkpoint stays behind (it continues configurations.bin),
    # the one at the end of its discarded taps goes.
    assert sorted(os.listdir(chain)) == ["chain.json", "checkpoint.discarded.bin", "taps.csv"]
    assert not os.path.exists(stale)  # the run's copy is replaced as a whole
    assert os.path.isdir(os.path.join(dest, "study.shard_1", "point_000"))  # other runs untouched
    with open(os.path.join(dest, "README.md")) as f:
        assert f.read() == "kept"


def test_progress_refuses_a_directory_that_is_not_a_run(tmp_path):
    root, dest = str(tmp_path / "study"), str(tmp_path / "docs")
    a = _shard(root, "study.shard_0", 3)
    assert _progress(dest, a).returncode == 0
    empty = str(tmp_path / "study" / "not_a_run")
    os.makedirs(empty)
    r = _progress(dest, a, empty)
    assert r.returncode == 1
    assert "not_a_run: no summary.json" in r.stdout, r.stdout
    # Nothing replaced: the earlier copy of shard 0 is still there.
    assert os.path.isfile(os.path.join(dest, "study.shard_0", "point_000", "replica_000", "taps.csv"))


def test_progress_warns_of_a_recorded_chain_it_cannot_resume(tmp_path):
    root, dest = str(tmp_path / "study"), str(tmp_path / "docs")
    a = _shard(root, "study.shard_0", 3)
    _write(os.path.join(a, "point_000", "replica_000", "taps.csv"), "tap,recorded\n0,0\n1,0\n2,1\n")
    r = _progress(dest, a)
    assert r.returncode == 0, r.stdout
    assert "has recorded taps but no checkpoint.discarded.bin" in r.stdout, r.stdout
