"""phi, psi6 and the in-arch fraction against Gamma: monodisperse runs (grey) against
bidisperse ones (green), N = 512 solid triangles and N = 2048 open circles as in the
report. Means with their between-replica sems, from each run's analysis.json."""
from . import style
from .plots import errorbar_vs_gamma
from .run_data import RunData

MONO = style.GREY
MIX = "#1a9641"
# Frictionless jamming of the 50:50 mix at ratio 1.4 (O'Hern et al. 2003; 2D bidisperse
# packings give 0.84): the ceiling of a frictional tapped packing of the mix.
PHI_J_MIX = 0.84
PANELS = (("phi", r"packing fraction $\phi$ [$-$]"),
          ("psi6", r"bond order $\psi_6$ [$-$]"),
          ("in_arch_fraction", r"fraction of grains in arches [$-$]"))


def _label(run, kind):
    return "%s, N = %d" % (kind, run.grains)


def draw(mono_dirs, mix_dirs, out_dir, name, formats):
    """Writes the figure; returns (file names, plotted) where plotted[label][quantity]
    is the (gamma, mean, sem) drawn."""
    style.setup()
    fig, axes = style.new_figure("size_mix", ncols=3)
    plotted = {}
    groups = [(RunData(d), "monodisperse", MONO) for d in mono_dirs] + \
             [(RunData(d), "bidisperse", MIX) for d in mix_dirs]
    for rank, (run, kind, colour) in enumerate(groups):
        label = _label(run, kind)
        plotted[label] = {}
        for ax, (quantity, _) in zip(axes, PANELS):
            if errorbar_vs_gamma(ax, run, rank, quantity, colour, label):
                plotted[label][quantity] = run.series(quantity)
    for k, (ax, (_, ylabel)) in enumerate(zip(axes, PANELS)):
        style.panel_label(ax, "abc"[k])
        ax.set_xlabel(r"$\Gamma$")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    if mix_dirs:
        axes[0].axhline(PHI_J_MIX, color=MIX, linestyle=(0, (4, 3)), linewidth=0.9,
                        label=r"$\phi_J \approx %.2f$ of the mix (frictionless)" % PHI_J_MIX)
    axes[0].legend(loc="best")
    fig.suptitle("Tapped steady state: one size (grey) against a 50:50 mix at diameter ratio 1.4 (green)")
    fig.tight_layout()
    return style.save(fig, out_dir, name, formats), plotted
