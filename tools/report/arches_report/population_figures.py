"""Figs. 4-7 compare two populations (MSC vs non-MSC contacts, in-arch vs
out-of-arch grains), blue vs red, as means against Gamma (Figs. 4 and 6) or as
PDFs at Gamma_min (Figs. 5 and 7). One parametrised drawing each."""
from . import plots, style, tail_curves
from .run_data import slab_text


def draw_means(name, title, panels, runs, out_dir, formats):
    """panels: [(quantity_blue, quantity_red, label_blue, label_red, y_label)] -> one axis each."""
    fig, axes = style.new_figure(name, ncols=len(panels))
    fig.subplots_adjust(left=0.07, right=0.985, bottom=0.13, top=0.86, wspace=0.25)
    for ax, (q_blue, q_red, l_blue, l_red, y_label), letter in zip(axes, panels, "ab"):
        for rank, run in enumerate(runs):
            plots.errorbar_vs_gamma(ax, run, rank, q_blue, style.BLUE, "%s, %s" % (l_blue, run.label))
            plots.errorbar_vs_gamma(ax, run, rank, q_red, style.RED, "%s, %s" % (l_red, run.label))
            plots.mark_gamma_min(ax, run, rank)
        plots.gamma_axis(ax)
        ax.set_ylabel(y_label)
        if ax.has_data():
            ax.legend(loc="best")
        else:
            style.no_data(ax)
        style.panel_label(ax, letter)
    fig.suptitle(title, fontsize=12)
    return style.save(fig, out_dir, name, formats)


def finish_pdf_axis(ax, x_label, log_y):
    """Scale, labels, grid and legend of a PDF panel ("not available" if it is empty)."""
    if log_y:
        ax.set_yscale("log")
    else:
        ax.set_ylim(bottom=0)
    ax.set_xlabel(x_label)
    ax.set_ylabel("PDF")
    ax.grid(True, color="#dddddd", linewidth=0.6)
    if ax.has_data():
        ax.legend(loc="upper right", fontsize=8.5)
    else:
        style.no_data(ax)


def draw_pdfs(name, title, table_name, panels, runs, out_dir, formats, log_y, fit_tails):
    """panels: [(population_blue, population_red, label_blue, label_red, x_label)];
    PDFs at each run's point nearest Gamma_min."""
    fig, axes = style.new_figure(name, ncols=len(panels))
    fig.subplots_adjust(left=0.07, right=0.985, bottom=0.13, top=0.86, wspace=0.22)
    for ax, (p_blue, p_red, l_blue, l_red, x_label), letter in zip(axes, panels, "ab"):
        for rank, run in enumerate(runs):
            point = run.point_at_gamma_min()
            if point is None:
                continue
            g = point["gamma"]
            table = run.table(table_name)
            for pop, colour, lab in ((p_blue, style.BLUE, l_blue), (p_red, style.RED, l_red)):
                xy = plots.pdf_points(table, g, pop, drop_zeros=log_y)
                if xy is None:
                    continue
                fit = point.get("tail_fits", {}).get(pop)
                extra = tail_curves.alpha_text(fit) if fit_tails else ""
                label = r"%s, %s, $\Gamma = %.2f$" % (lab, run.label, g) + ("\n  tail " + extra if extra else "")
                plots.plot_pdf(ax, xy, run, rank, colour, label, linestyle="none" if log_y else "-")
                curve = tail_curves.tail_curve(fit, x_max=float(xy[0].max())) if fit_tails else None
                if curve is not None:
                    ax.plot(*curve, color=colour, linewidth=1.4, linestyle="-" if rank == 0 else "--")
        finish_pdf_axis(ax, x_label, log_y)
        if fit_tails and ax.has_data():
            ax.text(0.03, 0.03, r"lines: fitted tails $\propto e^{-c x^\alpha}$ ($x > 1$); "
                    r"$\alpha$: 95% interval", transform=ax.transAxes, fontsize=8.5, color=style.GREY)
        style.panel_label(ax, letter)
    fig.suptitle(title, fontsize=12)
    return style.save(fig, out_dir, name, formats)


def draw_fig4(runs, out_dir, formats):
    return draw_means("fig4_msc_forces", "Fig. 4  Mean contact forces, " + slab_text(runs), [
        ("msc_fn", "non_msc_fn", "MSC", "non-MSC", r"$\langle F_n \rangle$ [$mg$]"),
        ("msc_ft", "non_msc_ft", "MSC", "non-MSC", r"$\langle |F_t| \rangle$ [$mg$]")], runs, out_dir, formats)


def draw_fig5(runs, out_dir, formats):
    return draw_pdfs("fig5_force_pdfs", r"Fig. 5  Contact-force PDFs near $\Gamma_{\min}$, " + slab_text(runs),
                     "fig5_force_pdfs", [
                         ("msc_fn", "non_msc_fn", "MSC", "non-MSC", r"$F_n / \langle F_n \rangle$"),
                         ("msc_ft", "non_msc_ft", "MSC", "non-MSC", r"$|F_t| / \langle |F_t| \rangle$")],
                     runs, out_dir, formats, log_y=True, fit_tails=True)


def draw_fig6(runs, out_dir, formats):
    return draw_means("fig6_stress_means", "Fig. 6  Mean grain stress, " + slab_text(runs), [
        ("in_arch_trace", "out_arch_trace", "in-arch", "out-of-arch", r"$\langle$Tr$\sigma\rangle$ [$mg/d$]"),
        ("in_arch_dev", "out_arch_dev", "in-arch", "out-of-arch", r"$\langle$Dev$\sigma\rangle$ [$mg/d$]")],
        runs, out_dir, formats)


def draw_fig7(runs, out_dir, formats):
    return draw_pdfs("fig7_stress_pdfs", r"Fig. 7  Grain-stress PDFs near $\Gamma_{\min}$, " + slab_text(runs),
                     "fig7_stress_pdfs", [
                         ("in_arch_trace", "out_arch_trace", "in-arch", "out-of-arch",
                          r"Tr$\sigma$ / $\langle$Tr$\sigma\rangle_{\rm slab}$"),
                         ("in_arch_dev", "out_arch_dev", "in-arch", "out-of-arch",
                          r"Dev$\sigma$ / $\langle$Tr$\sigma\rangle_{\rm slab}$")],
                     runs, out_dir, formats, log_y=False, fit_tails=False)


SPECIES = (("fn_small_small", style.BLUE, "small-small"), ("fn_small_large", style.GREY, "small-large"),
           ("fn_large_large", style.RED, "large-large"))


def draw_species_pdfs(runs, out_dir, formats):
    """F_n PDFs by contact species at Gamma_min, for the polydisperse runs; None
    (no figure) if no run has fn_pdfs_by_species.csv."""
    import os
    from .run_data import read_table
    tables = [(run, read_table(os.path.join(run.directory, "fn_pdfs_by_species.csv"))) for run in runs]
    tables = [(run, t) for run, t in tables if t is not None]
    if not tables:
        return None
    name = "fn_pdfs_by_species"
    fig, ax = style.new_figure(name)
    fig.subplots_adjust(left=0.12, right=0.97, bottom=0.13, top=0.88)
    for rank, (run, table) in enumerate(tables):
        point = run.point_at_gamma_min()
        if point is None:
            continue
        for pop, colour, lab in SPECIES:
            xy = plots.pdf_points(table, point["gamma"], pop, drop_zeros=True)
            if xy is not None:
                plots.plot_pdf(ax, xy, run, rank, colour, r"%s, %s, $\Gamma = %.2f$" % (lab, run.label, point["gamma"]),
                               linestyle="none")
    finish_pdf_axis(ax, r"$F_n / \langle F_n \rangle$", log_y=True)
    fig.suptitle(r"Contact forces by species near $\Gamma_{\min}$, " + slab_text(runs), fontsize=12)
    return style.save(fig, out_dir, name, formats)
