#!/usr/bin/env python3
"""Publish a finished run's small outputs under docs/results/, and check that a
published report regenerates byte for byte.

  publish_results.py --arches BIN --out DEST RUN [RUN ...] [--name LABEL ...]
      Copies, for every RUN, what a reader needs and what `arches report` reads
      into DEST/LABEL (default label: the run directory's base name):
        analysis.json, the figure CSVs, summary.json, scenario.resolved.json,
        extensions.json (a run that was extended), every point_k/point.json (the pooled point) and every
        point_k/replica_r/{taps.csv, chain.json} (the per-tap table of every
        replica and its summary).
      Never configurations.bin, checkpoints or dumps: they are the large files
      the analysis is recomputed from, not results (docs/outputs.md).
      Then runs `arches report LABEL [LABEL ...] --out . --format png,svg` inside
      DEST (relative paths, so the report names the runs the same way on every
      machine) and writes DEST/report_inputs.txt, the labels in order, which
      --check replays.  Refuses a DEST that already holds files: nothing
      published is overwritten.

  publish_results.py --arches BIN --check DEST [DEST ...]
      Renders the report of DEST again from its committed inputs into a
      temporary directory and compares report.md, report.html, report.json and
      every figure file byte for byte.  Exit 1 with the first differing file.

  publish_results.py --progress DEST RUN [RUN ...] [--name LABEL ...]
      The small outputs of runs still going (a long study's shards between
      sittings), for committing as they grow: the same files as a publication
      (without requiring analysis.json), into DEST/LABEL, which is replaced
      as a whole by each call; nothing else in DEST is touched, and no report
      is rendered.  With them go the checkpoints that let the run go on on
      another machine from the copy alone (`cp -r DEST/LABEL RUN` then
      `arches run SCENARIO --out RUN --resume`): every chain's
      checkpoint.discarded.bin (the chain at the end of its discarded taps,
      from which its recorded taps run again to the same bytes) and the
      checkpoint.bin of every chain not yet done (used when it has recorded
      nothing, since then it needs no configurations.bin).  Never
      configurations.bin or dumps (docs/outputs.md, "checkpoint.bin and exact
      resume").

  publish_results.py --check-size DEST --max-mb 20
      Fails if DEST holds more than the given size in all.
"""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile

RUN_FILES = ("analysis.json", "summary.json", "scenario.resolved.json", "extensions.json")
CHAIN_FILES = ("taps.csv", "chain.json")
REPORT_FILES = ("report.md", "report.html", "report.json")
INPUTS = "report_inputs.txt"


def fail(msg):
    print("publish_results: error: " + msg, file=sys.stderr)
    sys.exit(1)


def copy_run(run, dest):
    if not os.path.isfile(os.path.join(run, "analysis.json")):
        fail("%s: no analysis.json (run `arches analyze %s` first)" % (run, run))
    copy_small_outputs(run, dest)


# The files a reader needs: RUN_FILES and the run's CSVs, every point.json and
# every replica's CHAIN_FILES.
def copy_small_outputs(run, dest, checkpoints=False):
    if not os.path.isfile(os.path.join(run, "summary.json")):
        fail("%s: no summary.json (not a run directory)" % run)
    os.makedirs(dest)
    for name in sorted(os.listdir(run)):
        src = os.path.join(run, name)
        if name in RUN_FILES or (name.endswith(".csv") and os.path.isfile(src)):
            shutil.copy2(src, os.path.join(dest, name))
        elif name.startswith("point_") and os.path.isdir(src):
            pdir = os.path.join(dest, name)
            os.makedirs(pdir)
            if os.path.isfile(os.path.join(src, "point.json")):
                shutil.copy2(os.path.join(src, "point.json"), pdir)
            for rep in sorted(os.listdir(src)):
                rsrc = os.path.join(src, rep)
                if not (rep.startswith("replica_") and os.path.isdir(rsrc)):
                    continue
                rdst = os.path.join(pdir, rep)
                os.makedirs(rdst)
                # The checkpoints first: a chain going on appends to taps.csv after
                # it writes a checkpoint, so the taps.csv copied after it is at
                # least as long as the checkpoint counts (a resume cuts it back).
                if checkpoints:
                    for f in resume_checkpoints(rsrc):
                        shutil.copy2(os.path.join(rsrc, f), rdst)
                for f in CHAIN_FILES:
                    if os.path.isfile(os.path.join(rsrc, f)):
                        shutil.copy2(os.path.join(rsrc, f), rdst)


# The checkpoints of a chain that resume it without its large files.
def resume_checkpoints(chain):
    names = []
    if not os.path.isfile(os.path.join(chain, "chain.json")) and os.path.isfile(os.path.join(chain, "checkpoint.bin")):
        names.append("checkpoint.bin")
    if os.path.isfile(os.path.join(chain, "checkpoint.discarded.bin")):
        names.append("checkpoint.discarded.bin")
    elif recorded_any(os.path.join(chain, "taps.csv")):
        print("publish_results: warning: %s has recorded taps but no checkpoint.discarded.bin (a build before it "
              "was written): from this copy it would run again from its deposition" % chain, file=sys.stderr)
    return names


def recorded_any(taps_csv):
    if not os.path.isfile(taps_csv):
        return False
    with open(taps_csv) as f:
        header = f.readline().strip().split(",")
        if "recorded" not in header:
            return False
        col = header.index("recorded")
        return any(len(row) > col and row[col] == "1" for row in (line.strip().split(",") for line in f))


def render(arches, dest, labels, out):
    cmd = [arches, "report"] + labels + ["--out", out, "--format", "png,svg"]
    r = subprocess.run(cmd, cwd=dest, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        fail("`%s` in %s failed (exit %d):\n%s" % (" ".join(cmd), dest, r.returncode, r.stdout))


def run_labels(a):
    labels = a.name or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        fail("%d --name labels for %d runs" % (len(labels), len(a.runs)))
    if len(set(labels)) != len(labels):
        fail("two runs would be published under the same label: %s" % ", ".join(labels))
    for label in labels:
        if label in ("", ".", "..") or os.sep in label:
            fail("label %r: expected a plain directory name" % label)
    return labels


def progress(a):
    labels = run_labels(a)
    os.makedirs(a.progress, exist_ok=True)
    for run, label in zip(a.runs, labels):
        if not os.path.isfile(os.path.join(run, "summary.json")):
            fail("%s: no summary.json (not a run directory)" % run)  # before anything is replaced
    for run, label in zip(a.runs, labels):
        dest = os.path.join(a.progress, label)
        if os.path.isdir(dest):
            shutil.rmtree(dest)
        copy_small_outputs(run, dest, checkpoints=True)
    print("publish_results: progress of %d runs in %s (%.1f MB)" % (len(labels), a.progress, size_mb(a.progress)))


def publish(a):
    labels = run_labels(a)
    if os.path.exists(a.out) and os.listdir(a.out):
        fail("%s: already holds files; publish into a new or empty directory" % a.out)
    os.makedirs(a.out, exist_ok=True)
    for run, label in zip(a.runs, labels):
        copy_run(run, os.path.join(a.out, label))
    render(a.arches, a.out, labels, ".")
    with open(os.path.join(a.out, INPUTS), "w") as f:
        f.write("\n".join(labels) + "\n")
    print("publish_results: %s (%.1f MB)" % (a.out, size_mb(a.out)))


def size_mb(d):
    return sum(os.path.getsize(os.path.join(r, f)) for r, _, fs in os.walk(d) for f in fs) / 1e6


def check(a):
    for dest in a.check:
        path = os.path.join(dest, INPUTS)
        if not os.path.isfile(path):
            fail("%s: no %s (publish it with tools/publish_results.py)" % (dest, INPUTS))
        with open(path) as f:
            labels = [l.strip() for l in f if l.strip()]
        with tempfile.TemporaryDirectory(prefix="arches_report_check_") as tmp:
            # Rendered inside DEST with --out pointing outside, so that the
            # runs keep the names the committed report uses.
            render(a.arches, dest, labels, tmp)
            compared = 0
            for name in REPORT_FILES:
                if not filecmp.cmp(os.path.join(dest, name), os.path.join(tmp, name), shallow=False):
                    fail("%s: %s differs from the report rendered again from the committed inputs" % (dest, name))
                compared += 1
            mine = sorted(os.listdir(os.path.join(dest, "figures")))
            again = sorted(os.listdir(os.path.join(tmp, "figures")))
            if mine != again:
                fail("%s/figures: the committed figures %s are not the rendered ones %s" % (dest, mine, again))
            for name in mine:
                if not filecmp.cmp(os.path.join(dest, "figures", name), os.path.join(tmp, "figures", name),
                                   shallow=False):
                    fail("%s/figures/%s differs from the figure rendered again" % (dest, name))
                compared += 1
        print("publish_results: %s: %d files regenerate byte for byte" % (dest, compared))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="*")
    p.add_argument("--arches", help="the arches binary")
    p.add_argument("--out")
    p.add_argument("--name", action="append")
    p.add_argument("--check", nargs="+")
    p.add_argument("--progress", metavar="DEST")
    p.add_argument("--check-size")
    p.add_argument("--max-mb", type=float, default=20.0)
    a = p.parse_args()
    if a.arches:
        a.arches = os.path.abspath(a.arches)  # run from inside DEST
    if a.check_size:
        mb = size_mb(a.check_size)
        if mb > a.max_mb:
            fail("%s holds %.1f MB, more than %.0f MB" % (a.check_size, mb, a.max_mb))
        print("publish_results: %s: %.1f MB (at most %.0f)" % (a.check_size, mb, a.max_mb))
        return
    if a.progress:
        if not a.runs:
            p.error("--progress DEST needs the RUN directories")
        progress(a)
        return
    if not a.arches:
        fail("--arches BIN is required")
    if a.check:
        check(a)
    elif a.out and a.runs:
        publish(a)
    else:
        p.error("give --out DEST RUN [RUN ...], --progress DEST RUN [RUN ...], --check DEST or --check-size DEST")


if __name__ == "__main__":
    main()
