"""Command line: python3 tools/report/make_report.py DIR [DIR2 ...] [--out REPORT_DIR] [--format png,svg]"""
import argparse
import json
import os
import sys

from . import document, evaluation, style
from . import fig1_snapshot, fig2_structure, fig3_normal_force, population_figures, tap_series_figures
from .run_data import RunData

FIGURES = [
    ("fig1_snapshots", fig1_snapshot.draw),
    ("fig1_snapshots_psi6", fig1_snapshot.draw_psi6),
    ("fig2_phi_arches", fig2_structure.draw),
    ("fig3_normal_force", fig3_normal_force.draw),
    ("fig4_msc_forces", population_figures.draw_fig4),
    ("fig5_force_pdfs", population_figures.draw_fig5),
    ("fig6_stress_means", population_figures.draw_fig6),
    ("fig7_stress_pdfs", population_figures.draw_fig7),
    ("phi_psi6", tap_series_figures.draw_phi_psi6),
    ("wall_loads", tap_series_figures.draw_wall_loads),
]
# Figures only some runs can draw (their draw returns None otherwise, and the report has no entry).
OPTIONAL_FIGURES = [
    ("fn_pdfs_by_species", population_figures.draw_species_pdfs),
]
FORMATS = ("png", "svg", "pdf")


def parse(argv):
    p = argparse.ArgumentParser(prog="arches report", description=__doc__)
    p.add_argument("dirs", nargs="+", help="run directories holding analysis.json and the figure CSVs")
    p.add_argument("--out", help="report directory (default: the first DIR)")
    p.add_argument("--format", default="png,svg", help="comma-separated figure formats among png, svg, pdf")
    a = p.parse_args(argv)
    a.formats = [f.strip().lower() for f in a.format.split(",") if f.strip()]
    bad = [f for f in a.formats if f not in FORMATS]
    if bad or not a.formats:
        p.error("--format: %r is not among %s" % (",".join(bad) or a.format, ", ".join(FORMATS)))
    if "png" not in a.formats:
        a.formats.insert(0, "png")   # the report embeds PNGs
    return a


def main(argv=None):
    a = parse(sys.argv[1:] if argv is None else argv)
    for d in a.dirs:
        if not os.path.isdir(d):
            print("arches report: error: %s: not a directory" % d, file=sys.stderr)
            return 2
        if not os.path.isfile(os.path.join(d, "analysis.json")):
            print("arches report: error: %s: no analysis.json (run `arches run` first, or point at a run "
                  "directory)" % d, file=sys.stderr)
            return 2
    runs = sorted((RunData(d) for d in a.dirs), key=lambda r: r.grains)
    out = a.out or a.dirs[0]
    fig_dir = os.path.join(out, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    style.setup()
    figures = {}
    for name, draw in FIGURES:
        figures[name] = draw(runs, fig_dir, a.formats)
    for name, draw in OPTIONAL_FIGURES:
        files = draw(runs, fig_dir, a.formats)
        if files:
            figures[name] = files
    claim_sets = [evaluation.evaluate(r) for r in runs]
    bound_sets = [evaluation.evaluate_bounds(r) for r in runs]
    bl = document.blocks(runs, figures, claim_sets, bound_sets)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(document.to_markdown(bl, "figures"))
    with open(os.path.join(out, "report.html"), "w") as f:
        f.write(document.to_html(bl, "figures"))
    sizes = {n: style.figure_size(n, len(runs)) for n in figures}
    manifest = {"figures": {n: {"files": fs, "size_px": [int(round(sizes[n][0] * style.DPI)),
                                                          int(round(sizes[n][1] * style.DPI))]}
                            for n, fs in figures.items()},
                "claims": [dict(run=r.directory, grains=r.grains, **c.as_json())
                           for r, cs in zip(runs, claim_sets) for c in cs],
                "bounds": [dict(run=r.directory, grains=r.grains, **c.as_json())
                           for r, cs in zip(runs, bound_sets) for c in cs]}
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(manifest, f, indent=1, ensure_ascii=False)
        f.write("\n")
    print("arches report: %s" % os.path.join(out, "report.html"))
    print("arches report: %s" % os.path.join(out, "report.md"))
    return 0
