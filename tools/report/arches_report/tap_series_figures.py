"""Figures of every replica's per-tap series (tap_series.csv): how each chain
moves, which the point means of Figs. 2-7 hide.

phi_psi6: phi against the bond order psi6 over the taps, one colour per Gamma;
  a chain that crystallises moves to the upper right, and replicas of one Gamma
  that sit apart are the between-replica spread of the error bars.
wall_loads: the floor's normal load and the side walls' normal and shear loads
  against tap number, with the pile's weight N m g: floor normal - side shears
  = N m g at rest, so a negative shear is weight the walls hold up."""
import numpy as np

from . import style

NAME_PHI_PSI6 = "phi_psi6"
NAME_WALL_LOADS = "wall_loads"


def gamma_colours(gammas):
    """One colour per Gamma, in the order of Gamma (a sequential map: the eye reads the order)."""
    import matplotlib.pyplot as plt
    cmap = plt.get_cmap("plasma")
    n = len(gammas)
    return {g: cmap(0.85 * k / max(n - 1, 1)) for k, g in enumerate(gammas)}


def _series(run):
    t = run.table("tap_series")
    if t is None or t.rows == 0 or not t.has("gamma", "replica", "first_tap", "phi"):
        return None
    return t


def _chains(t, gamma):
    """(replica, rows) of one Gamma, each in tap order."""
    rows = t.at_gamma(gamma)
    for r in np.unique(rows["replica"]):
        chain = rows.where(rows["replica"] == r)
        order = np.argsort(chain["first_tap"])
        chain.columns = {k: v[order] for k, v in chain.columns.items()}
        yield int(r), chain


def _tap_axis(chain):
    """The tap number at the centre of each entry (an entry is a block of taps beyond series_capacity)."""
    width = chain["taps_per_entry"] if chain.has("taps_per_entry") else np.ones(chain.rows)
    return chain["first_tap"] + 0.5 * (width - 1)


def draw_phi_psi6(runs, out_dir, formats):
    fig, ax = style.new_figure(NAME_PHI_PSI6)
    fig.subplots_adjust(left=0.11, right=0.78, bottom=0.12, top=0.88)
    for rank, run in enumerate(runs):
        t = _series(run)
        if t is None or not t.has("psi6"):
            continue
        gammas = sorted(set(t["gamma"].tolist()))
        colours = gamma_colours(gammas)
        for g in gammas:
            for r, chain in _chains(t, g):
                ok = np.isfinite(chain["psi6"]) & np.isfinite(chain["phi"])
                kw = style.marker_kwargs(run.grains, rank, colours[g])
                ax.plot(chain["psi6"][ok], chain["phi"][ok], linestyle="-", linewidth=0.4, alpha=0.8,
                        markersize=3.5, label=(r"%s, $\Gamma = %.2f$" % (run.label, g)) if r == 0 else None, **kw)
    ax.set_xlabel(r"$\psi_6$: mean $|\psi_6|$ of the grains in the $\phi$ slab [$-$]")
    ax.set_ylabel(r"packing fraction $\phi$ [$-$]")
    ax.grid(True, color="#dddddd", linewidth=0.6)
    if ax.has_data():
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8.5,
                  title="one colour per Γ,\nlines join a replica's taps", title_fontsize=8.5)
    else:
        style.no_data(ax, "tap_series.csv with psi6 is not in this run")
    fig.suptitle(r"$\phi$ against the bond order $\psi_6$, every tap of every replica", fontsize=12)
    return style.save(fig, out_dir, NAME_PHI_PSI6, formats)


WALL_PANELS = [
    # (title, [(column, line style, label)], y label)
    ("floor", [("floor_normal", "-", "normal")], r"floor normal load [$mg$]"),
    ("side walls, normal", [("left_wall_normal", "-", "left"), ("right_wall_normal", "--", "right")],
     r"side-wall normal load [$mg$]"),
    ("side walls, shear", [("left_wall_shear", "-", "left"), ("right_wall_shear", "--", "right")],
     r"side-wall shear load along $+z$ [$mg$]"),
]


def _wall_row(axes, run, rank):
    t = _series(run)
    if t is None:
        for ax in axes:
            style.no_data(ax, "tap_series.csv is not in this run")
        return
    gammas = sorted(set(t["gamma"].tolist()))
    colours = gamma_colours(gammas)
    for ax, (title, columns, y_label) in zip(axes, WALL_PANELS):
        for g in gammas:
            for r, chain in _chains(t, g):
                x = _tap_axis(chain)
                for k, (col, ls, side) in enumerate(columns):
                    if chain.has(col):
                        label = r"$\Gamma = %.2f$" % g if (r == 0 and k == 0) else None
                        ax.plot(x, chain[col], linestyle=ls, linewidth=0.8, color=colours[g], alpha=0.85,
                                label=label)
        ax.set_title("%s (%s)%s" % (title, run.label, "; dashed: right wall" if len(columns) > 1 else ""),
                     fontsize=10)
        ax.set_xlabel("tap number")
        ax.set_ylabel(y_label)
        ax.grid(True, color="#dddddd", linewidth=0.6)
    if run.grains:
        # Units mg: the pile's weight N m g is N.
        axes[0].axhline(run.grains, color="black", linestyle=":", linewidth=1.2)
        axes[0].text(0.02, run.grains, r" $N\,m\,g$ = %d $mg$" % run.grains, transform=axes[0].get_yaxis_transform(),
                     va="bottom", fontsize=9)
    axes[2].axhline(0.0, color=style.GREY, linewidth=0.6)
    for ax, letter in zip(axes, "abc" if rank == 0 else "def"):
        style.panel_label(ax, letter)
    if axes[0].has_data():
        axes[0].legend(loc="lower right", fontsize=8, ncol=2)


def draw_wall_loads(runs, out_dir, formats):
    import matplotlib.pyplot as plt
    w, h = style.figure_size(NAME_WALL_LOADS, len(runs))
    fig, axes = plt.subplots(len(runs), 3, figsize=(w, h), dpi=style.DPI, squeeze=False)
    fig.subplots_adjust(left=0.06, right=0.985, bottom=0.12 / len(runs), top=1 - 0.14 / len(runs), wspace=0.28,
                        hspace=0.45)
    for rank, run in enumerate(runs):
        _wall_row(axes[rank], run, rank)
    fig.suptitle("Wall loads against tap number, every replica (floor normal − side-wall shears = N m g at rest)",
                 fontsize=12)
    return style.save(fig, out_dir, NAME_WALL_LOADS, formats)
