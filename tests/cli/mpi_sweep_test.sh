#!/usr/bin/env bash
# `mpirun -n 2 arches_mpi run` on one machine: the merged directory equals
# `arches run --jobs 1` of the same scenario byte for byte (every file but
# summary.json and checkpoint.bin, which hold wall-clock times), every point is
# run by exactly one rank, refusals and a failing rank give a nonzero exit and
# leave the output alone, and --resume finishes the sweep after a failure.
# Usage: mpi_sweep_test.sh ARCHES_MPI ARCHES_CLI MPIEXEC WORK_DIR (from ctest).
set -euo pipefail
MPI_APP=$1 CLI=$2 MPIEXEC=$3 WORK=$4
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"

# Open MPI on a CI box or in a container, as root, without a network: ranks
# started locally (plm isolated: no ssh), shared memory between them only (btl
# self,vader), no cross-memory attach (ptrace is often forbidden in containers),
# more ranks than cores allowed and no pinning (other tests run alongside).
export OMPI_MCA_btl_vader_single_copy_mechanism=none
flags=(--oversubscribe --bind-to none --mca plm isolated --mca btl self,vader)
if [ "$(id -u)" -eq 0 ]; then flags+=(--allow-run-as-root); fi
mpi_run() { "$MPIEXEC" "${flags[@]}" -n 2 "$MPI_APP" run "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
# diff -r also reports a file present on one side only.
same_tree() { diff -r -x summary.json -x checkpoint.bin -x checkpoint.discarded.bin -x .arches.lock "$1" "$2" > /dev/null; }
checksums() { (cd "$1" && find . -type f ! -name .arches.lock | sort | xargs md5sum); }

# The 3-point, 2-replica scenario of tests/cli/test_shard_merge.cpp (40 grains, 2 recorded taps).
cat > tiny.json <<'JSON'
{"name": "tiny", "system": {"grains": 40, "box_width": 5.0},
 "protocol": {"gamma": [3.0, 5.0, 8.0], "taps_discard": 0, "taps_record": 2, "replicas": 2},
 "output": {"dump": "lammps"}}
JSON

"$CLI" run tiny.json --out whole --jobs 1 --quiet
mpi_run tiny.json --out merged --quiet || fail "arches_mpi run exited with $?"

# 1. Byte for byte equal to the single-process run, and not vacuously: the 3
# point directories with their taps, frames and dump, and the analysis.
same_tree whole merged || { diff -rq -x summary.json -x checkpoint.bin -x checkpoint.discarded.bin -x .arches.lock whole merged >&2; fail "merged != whole"; }
for f in analysis.json fig2_phi_arches.csv scenario.resolved.json point_000/replica_000/taps.csv \
         point_001/replica_001/configurations.bin point_002/replica_000/dump.lammpstrj point_002/point.json \
         point_002/replica_001/chain.json; do
  [ -s "merged/$f" ] || fail "merged/$f missing or empty"
done
n_files=$(find whole -type f ! -name summary.json ! -name checkpoint.bin ! -name checkpoint.discarded.bin ! -name .arches.lock | wc -l)
[ "$n_files" -ge 35 ] || fail "only $n_files files compared"

# 2. Chain counts: 3 points done in the merged summary with the whole run's
# results; each chain (point, replica) done in exactly one rank directory.
python3 - <<'PY' || fail "point counts"
import json
m = json.load(open("merged/summary.json")); w = json.load(open("whole/summary.json"))
assert m["status"] == "complete" and m["shard"] == "0/1", (m["status"], m["shard"])
assert len(m["points"]) == 3 and all(p["status"] == "done" for p in m["points"])
assert [p["result"] for p in m["points"]] == [p["result"] for p in w["points"]]
owners = {(k, c): [] for k in range(3) for c in range(2)}
for r in range(2):
    s = json.load(open(f"merged.ranks/rank_{r}/summary.json"))
    assert s["shard"] == f"mpi rank {r} of 2" and s["status"] == "complete", (s["shard"], s["status"])
    for p in s["points"]:
        for c in p["replicas"]:
            assert c["status"] in ("done", "other shard"), c["status"]
            if c["status"] == "done": owners[(p["index"], c["replica"])].append(r)
assert all(len(v) == 1 for v in owners.values()), owners
print("chains per rank:", {r: [k for k, v in owners.items() if v == [r]] for r in range(2)})
PY

# 3. The comparison can fail: one changed byte, or one missing file.
cp -r merged tampered
printf 'x' >> tampered/point_001/replica_000/taps.csv
if same_tree whole tampered; then fail "a changed taps.csv was not detected"; fi
rm -rf tampered && cp -r merged tampered && rm tampered/point_002/point.json
if same_tree whole tampered; then fail "a missing point.json was not detected"; fi
rm -rf tampered

# 4. Refusals leave everything as it was: a second run into a finished --out
# without --resume; with --resume it is a finished run: nothing to do.
before=$(checksums merged)
if out=$(mpi_run tiny.json --out merged 2>&1); then fail "second run without --resume succeeded"; fi
grep -q "arches_mpi: error: merged: --out is not empty" <<<"$out" || fail "no 'not empty' error: $out"
out=$(mpi_run tiny.json --out merged --resume 2>&1) || fail "--resume of a finished run failed: $out"
grep -q "nothing to do" <<<"$out" || fail "no 'nothing to do': $out"
[ "$(checksums merged)" = "$before" ] || fail "a refused or empty run changed merged/"

# 5. A rank that fails (its rank directory is a file): nonzero exit, the rank
# named, nothing merged; the other rank's finished points are kept and
# --resume completes the sweep with the same bytes.
rm -rf merged merged.ranks/rank_1
touch merged.ranks/rank_1
if out=$(mpi_run tiny.json --out merged --resume 2>&1); then fail "a failing rank gave exit 0"; fi
grep -q "arches_mpi: error: rank 1: merged.ranks/rank_1: --out exists and is not a directory" <<<"$out" ||
  fail "rank 1's error missing: $out"
grep -q "failed on 1 of 2 ranks" <<<"$out" || fail "no summary of the failure: $out"
[ ! -e merged ] || fail "merged/ written although a rank failed"
rm merged.ranks/rank_1
mpi_run tiny.json --out merged --resume --quiet || fail "--resume after the failure exited with $?"
same_tree whole merged || fail "merged after --resume != whole"

# 6. start = "previous" cannot be split: one error line, nothing created.
if out=$(mpi_run tiny.json --out prev --set protocol.start=previous 2>&1); then fail "start=previous accepted"; fi
[ "$(grep -c "arches_mpi: error:" <<<"$out")" -eq 1 ] || fail "expected one error line: $out"
grep -q '/protocol/start is "previous"' <<<"$out" || fail "no /protocol/start in: $out"
[ ! -e prev ] && [ ! -e prev.ranks ] || fail "start=previous created directories"

# 7. A point that fails while it runs (a soft contact under a tap overlaps
# beyond max_overlap, as in tests/cli/test_run_cli.cpp): the rank says which point,
# tap and step, every rank exits nonzero, nothing is merged.
if out=$(mpi_run tiny.json --out soft --set contact_law.normal_stiffness=50 --set system.max_overlap=0.05 2>&1); then
  fail "a failing point gave exit 0"
fi
grep -q "arches_mpi: error: rank [01]: point [012] (Gamma = [358]), replica [01]: .*tap 0, step" <<<"$out" ||
  fail "no chain error: $out"
grep -q "the sweep failed on [12] of 2 ranks" <<<"$out" || fail "no summary of the failure: $out"
[ ! -e soft ] || fail "soft/ merged although points failed"

# 8. An interruption (Ctrl-C to mpirun once a rank has written its first
# checkpoint) and `--resume`: the sweep continues from the checkpoints and the
# merged directory is again byte for byte the single-process run's.
# 20 recorded taps (about 5 s in one process, 3 s on two ranks, against the ~1 s until the first
# checkpoint appears): with 4 taps the run sometimes finished before the Ctrl-C on a busy CI machine.
longer=(--set protocol.taps_record=20 --set output.checkpoint_interval=0.1 --set protocol.replicas=1)
"$CLI" run tiny.json --out whole4 --jobs 1 --quiet "${longer[@]}"
"$MPIEXEC" "${flags[@]}" -n 2 "$MPI_APP" run tiny.json --out cut --quiet "${longer[@]}" &
mpirun_pid=$!
for _ in $(seq 400); do
  compgen -G "cut.ranks/rank_*/point_*/replica_*/checkpoint.bin" > /dev/null && break
  sleep 0.025
done
kill -INT "$mpirun_pid"
wait "$mpirun_pid" && fail "the interrupted run exited 0"
[ ! -e cut ] || fail "the run finished before it was interrupted; the resume check would be vacuous"
mpi_run tiny.json --out cut --resume --quiet "${longer[@]}" || fail "--resume after the interruption exited with $?"
same_tree whole4 cut || { diff -rq -x summary.json -x checkpoint.bin -x checkpoint.discarded.bin -x .arches.lock whole4 cut >&2; fail "resumed != whole"; }

cd / && rm -rf "$WORK"
echo "mpi_sweep_test: all checks passed"
