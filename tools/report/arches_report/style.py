"""The paper's visual conventions and deterministic figure output.

N = 512: solid triangles; N = 2048: open circles (other sizes get further
open/solid markers). MSC / in-arch: blue; non-MSC / out-of-arch: red."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BLUE = "#1f4fbf"   # MSC, in-arch
RED = "#d62728"    # non-MSC, out-of-arch
GREY = "#555555"
AMBER = "#e08a00"   # Gamma_min marker
# Three tap intensities of Fig. 3 (lowest, Gamma_min, highest).
GAMMA_COLOURS = ("#2c7bb6", "#1a9641", "#d7191c")

DPI = 100
# Every figure has a fixed size (inches at DPI), so the PNG's pixel size is known
# in advance (tests/cli/test_report.cpp checks it). No bbox_inches="tight".
FIGURE_SIZES = {
    "fig1_snapshots": (12.0, 7.5),
    "fig2_phi_arches": (12.0, 4.0),
    "fig3_normal_force": (11.0, 4.5),
    "fig4_msc_forces": (11.0, 4.5),
    "fig5_force_pdfs": (11.0, 4.5),
    "fn_pdfs_by_species": (6.5, 4.5),
    "fig6_stress_means": (11.0, 4.5),
    "fig7_stress_pdfs": (11.0, 4.5),
    "fig1_snapshots_psi6": (12.0, 7.5),
    "phi_psi6": (9.0, 5.5),
    "size_mix": (15.0, 4.8),
    "wall_loads": (13.0, 4.5),
}
# Figures with one row of panels per run: their height is FIGURE_SIZES' times the runs.
ROW_PER_RUN = {"wall_loads"}


def figure_size(name, runs=1):
    """(width, height) [inches] of a figure drawn for `runs` run directories."""
    w, h = FIGURE_SIZES[name]
    return (w, h * max(runs, 1)) if name in ROW_PER_RUN else (w, h)

_MARKERS = {512: ("^", True), 2048: ("o", False)}
_OTHER = [("s", True), ("D", False), ("v", True), ("p", False)]


def setup():
    plt.rcParams.update({
        "font.size": 11,
        "axes.labelsize": 12,
        "axes.titlesize": 12,
        "legend.fontsize": 9.5,
        "legend.frameon": False,
        "lines.markersize": 6.5,
        "errorbar.capsize": 2.5,
        "svg.hashsalt": "arches",     # deterministic SVG ids
        "svg.fonttype": "path",
        "pdf.compression": 6,
        "path.simplify": False,
    })


def run_marker(grains, rank):
    """(marker, filled) of a system size, the paper's for 512 and 2048."""
    if grains in _MARKERS:
        return _MARKERS[grains]
    return _OTHER[rank % len(_OTHER)]


def marker_kwargs(grains, rank, colour):
    marker, filled = run_marker(grains, rank)
    return dict(marker=marker, color=colour, markeredgecolor=colour,
                markerfacecolor=colour if filled else "white", markeredgewidth=1.3)


def new_figure(name, ncols=1, nrows=1, **kw):
    w, h = FIGURE_SIZES[name]
    fig, axes = plt.subplots(nrows, ncols, figsize=(w, h), dpi=DPI, **kw)
    return fig, axes


def panel_label(ax, letter):
    ax.text(-0.02, 1.015, "(%s)" % letter, transform=ax.transAxes, ha="right", va="bottom",
            fontsize=13, fontweight="bold")


def no_data(ax, text="not available in this run"):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color=GREY, fontsize=11,
            wrap=True)


def save(fig, out_dir, name, formats):
    """Writes name.<fmt> for each format; returns the file names."""
    import os
    files = []
    for fmt in formats:
        path = os.path.join(out_dir, "%s.%s" % (name, fmt))
        meta = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None},
                "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}}.get(fmt)
        fig.savefig(path, format=fmt, dpi=DPI, metadata=meta)
        files.append(os.path.basename(path))
    plt.close(fig)
    return files
