"""Fig. 1: static piles at three tap intensities, disks coloured by Tr(sigma)
[mg/d] (the paper's panels (a)-(c)) or, as a second figure beside it, by the
grain's bond order |psi6| (fig1_snapshot_grains.csv psi6; 1 in a hexagonal
crystal), with a colour bar; arches as segments joining the centres of grains
connected by mutually stabilizing contacts."""
import math

import matplotlib.patheffects as pe
import numpy as np
from matplotlib.collections import EllipseCollection, LineCollection

from . import style

NAME = "fig1_snapshots"
NAME_PSI6 = "fig1_snapshots_psi6"

# What the disks can be coloured by: (CSV column, colour bar label, colour map, fixed range or None).
COLOURINGS = {
    "trace": ("trace", r"Tr$(\sigma)$ [$mg/d$]", "turbo", None),
    "psi6": ("psi6", r"$|\psi_6|$ [$-$] (1: hexagonal order)", "viridis", (0.0, 1.0)),
}


def chosen_gammas(run):
    g = run.representative_gammas()
    if not g:  # no analysis.json: whatever the snapshot CSV holds
        t = run.table("fig1_snapshot_grains")
        g = sorted(set(t["gamma"].tolist()))[:3] if t is not None and t.has("gamma") else []
    return g


def _panel(ax, run, gamma, norm, cmap, letter, column):
    grains = run.table("fig1_snapshot_grains").at_gamma(gamma)
    xy = np.column_stack([grains["x"], grains["z"]])
    trace = grains[column]
    disks = EllipseCollection(np.ones(len(xy)), np.ones(len(xy)), np.zeros(len(xy)), units="xy",
                              offsets=xy, offset_transform=ax.transData, cmap=cmap, norm=norm,
                              edgecolors="#333333", linewidths=0.25)
    disks.set_array(trace)
    ax.add_collection(disks)
    segs = run.table("fig1_snapshot_arches")
    n_arches = 0
    if segs is not None and segs.rows:
        s = segs.at_gamma(gamma)
        if s.rows:
            lines = np.stack([np.column_stack([s["xi"], s["zi"]]), np.column_stack([s["xj"], s["zj"]])], axis=1)
            lc = LineCollection(lines, colors="black", linewidths=1.6, capstyle="round",
                                path_effects=[pe.Stroke(linewidth=3.0, foreground="white"), pe.Normal()])
            ax.add_collection(lc)
            n_arches = len(set(s["arch"].tolist())) if s.has("arch") else 0
    width = run.box_width()
    floor = float(np.min(xy[:, 1]) - 0.5) if len(xy) else 0.0
    top = float(np.max(xy[:, 1]) + 0.5) if len(xy) else 1.0
    if math.isfinite(width):
        ax.plot([0, 0, width, width], [top + 1.5, floor, floor, top + 1.5], color="black", linewidth=1.5)
        ax.set_xlim(-0.8, width + 0.8)
    ax.set_ylim(floor - 0.8, top + 2.0)
    ax.set_aspect("equal")
    tap = int(grains["tap"][0]) if grains.has("tap") and grains.rows else -1
    ax.set_title(r"(%s)  $\Gamma = %.2f$" % (letter, gamma) + "\n" + "tap %d, %d arches" % (tap, n_arches),
                 fontsize=11)
    ax.set_xlabel(r"$x$ [$d$]")


def draw(runs, out_dir, formats, colouring="trace"):
    import matplotlib.pyplot as plt
    column, bar_label, cmap_name, fixed = COLOURINGS[colouring]
    name = NAME if colouring == "trace" else NAME_PSI6
    run = next((r for r in runs if r.grains == 512), runs[0])
    grains = run.table("fig1_snapshot_grains")
    gammas = chosen_gammas(run) if grains is not None and grains.rows and grains.has(column) else []
    fig = plt.figure(figsize=style.FIGURE_SIZES[name], dpi=style.DPI)
    if not gammas:
        ax = fig.add_subplot(1, 1, 1)
        ax.set_axis_off()
        style.no_data(ax, "Fig. 1: no snapshot with %s in %s (fig1_snapshot_grains.csv)" % (column, run.directory))
        return style.save(fig, out_dir, name, formats)
    if fixed:
        norm = plt.Normalize(vmin=fixed[0], vmax=fixed[1])
    else:
        values = np.concatenate([grains.at_gamma(g)[column] for g in gammas])
        vmax = float(np.nanpercentile(values, 99.5)) if values.size else 1.0
        norm = plt.Normalize(vmin=0.0, vmax=vmax if vmax > 0 else 1.0)
    cmap = plt.get_cmap(cmap_name)
    n = len(gammas)
    left, right, gap = 0.06, 0.86, 0.04
    w = (right - left - gap * (n - 1)) / n
    for k, g in enumerate(gammas):
        ax = fig.add_axes([left + k * (w + gap), 0.08, w, 0.80])
        _panel(ax, run, g, norm, cmap, "abcdef"[k], column)
        if k == 0:
            ax.set_ylabel(r"$z$ [$d$]")
    cax = fig.add_axes([0.89, 0.15, 0.018, 0.66])
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    bar = fig.colorbar(sm, cax=cax, extend="neither" if fixed else "max")
    bar.set_label(bar_label)
    what = "" if colouring == "trace" else r", coloured by the bond order $|\psi_6|$"
    fig.suptitle("Fig. 1  Static piles (%s)%s; black segments: arches (grains joined by mutually stabilizing "
                 "contacts)" % (run.label, what), fontsize=12)
    return style.save(fig, out_dir, name, formats)


def draw_psi6(runs, out_dir, formats):
    return draw(runs, out_dir, formats, colouring="psi6")
