"""The report's section "What the model says that the paper does not": its
findings, each a table and a paragraph written from analysis.json alone (no
number is typed in here; every one carries its between-replica sem).

- crystallization under taps: phi against psi6 over every replica;
- locked-in stress: the wall loads at rest, against the weight N m g;
- the arches' sensitivity to the near-tie margin of the supports;
- the drift of phi left at the steady points, each unresolved, taken together;
- N = 512 against N = 2048 at the Gamma points both sizes ran.

Units: phi, psi6 and fractions are dimensionless; loads are in units of the
pile's weight N m g. A point that is not steady (convergence.steady) is marked
with a dagger: its numbers are shown, and its sem understates its error."""
import math

import numpy as np

from .run_data import PAPER_GAMMA_MIN, mean_sem, value
from .student_t import normal_quantile, t_cdf

DAGGER = "†"


def _pm(mean, sem, fmt="%.3f"):
    if not math.isfinite(mean):
        return "n/a"
    return (fmt % mean) + ((" ± " + fmt % sem) if math.isfinite(sem) else "")


def _span(lo, hi, fmt="%.2f"):
    """A range as "lo–hi", or one number when both ends print alike."""
    a, b = fmt % lo, fmt % hi
    return a if a == b else a + "–" + b


def _points_phrase(count):
    return "%d Γ point%s" % (count, "" if count == 1 else "s")


def _gamma(point):
    return "%.2f%s" % (point["gamma"], "" if value(point, "convergence", "steady") is True else DAGGER)


def _replica_means(point, name):
    return [float(x) for x in (value(point, name, "replica_means") or []) if x is not None]


def _trend(r):
    if not math.isfinite(r):
        return "shows no measurable relation to"
    if r > 0.5:
        return "rises with"
    if r < -0.5:
        return "falls with"
    return "is only weakly related to"


def crystallization(run):
    """Table and text: phi, psi6 and the crystalline fraction per point, and the
    least-squares line of the replicas' phi against their psi6."""
    rows, xs, ys, spreads = [], [], [], []
    for p in run.points:
        phi, psi6, cryst = mean_sem(p, "phi"), mean_sem(p, "psi6"), mean_sem(p, "crystalline_fraction")
        rows.append([_gamma(p), _pm(*phi, fmt="%.4f"), _pm(*psi6), _pm(*cryst)])
        a, b = _replica_means(p, "psi6"), _replica_means(p, "phi")
        if len(a) == len(b):
            xs += a
            ys += b
        sd = value(p, "phi", "sd_between")
        if sd is not None:
            spreads.append(float(sd))
    table = (["Γ", "φ", "ψ6", "crystalline fraction"], rows)
    if len(xs) < 3 or np.ptp(xs) == 0:
        return table, "%s: too few replicas to relate φ to ψ6." % run.label
    slope, _ = np.polyfit(xs, ys, 1)
    r = float(np.corrcoef(xs, ys)[0, 1])
    means = [mean_sem(p, "phi")[0] for p in run.points]
    spread = _span(min(spreads), max(spreads), "%.4f") if spreads else "n/a"
    compared = ("compares with the change of the mean φ over the whole Γ range (%.4f)" % (max(means) - min(means))
                if len(means) > 1 else "is the whole spread at its one Γ point")
    text = ("%s: over the %d replicas of %s, a replica's φ %s its ψ6 (least squares dφ/dψ6 = %.3f, "
            "r = %.2f). Tapped monodisperse disks crystallize, and each deposit stops at its own degree of "
            "order: the spread of φ between replicas at one Γ (sd %s) %s. The paper's φ(Γ) is one chain per "
            "point, so this spread was in its curve but not in its error bars."
            % (run.label, len(xs), "all Γ points" if len(means) > 1 else "its one Γ point", _trend(r), slope, r,
               spread, compared))
    return table, text


def wall_loads(run):
    """Table and text: the mean loads of the floor and the side walls at rest, in N m g."""
    n = float(run.grains or math.nan)
    rows, side = [], []
    for p in run.points:
        fl = mean_sem(p, "floor_normal")
        ln, rn = mean_sem(p, "left_wall_normal"), mean_sem(p, "right_wall_normal")
        ls, rs = mean_sem(p, "left_wall_shear"), mean_sem(p, "right_wall_shear")
        sn = ((ln[0] + rn[0]) / 2 / n, math.hypot(ln[1], rn[1]) / 2 / n)
        side.append((p["gamma"], sn))
        rows.append([_gamma(p), _pm(fl[0] / n, fl[1] / n), _pm(sn[0], sn[1]),
                     _pm(ls[0] / n, ls[1] / n), _pm(rs[0] / n, rs[1] / n)])
    table = (["Γ", "floor normal / Nmg", "side-wall normal (mean of both) / Nmg", "left shear / Nmg",
              "right shear / Nmg"], rows)
    finite = [(g, s) for g, s in side if math.isfinite(s[0])]
    if not finite:
        return table, "%s: the wall loads are not available." % run.label
    if len(finite) == 1:
        g0, a = finite[0]
        return table, ("%s: a pile at rest presses on its side walls with a mean normal load of %s N m g at "
                       "Γ = %.2f, the one point of this run: stress the tap locks in (see the other size for its "
                       "change with Γ)." % (run.label, _pm(*a), g0))
    (g0, a), (g1, b) = finite[0], finite[-1]
    diff, err = b[0] - a[0], math.hypot(a[1], b[1])
    z = diff / err if err > 0 else math.inf
    verdict = ("larger" if diff > 0 else "smaller") if abs(z) >= 2 else "the same within 2 sem"
    text = ("%s: a pile at rest presses on its side walls with a mean normal load of %s N m g at Γ = %.2f and "
            "%s N m g at Γ = %.2f (%s; difference %.3f ± %.3f). That horizontal load is stress the tap "
            "locks in: the weight goes down through the floor and the walls' friction, and the horizontal "
            "stress is what the last settle left, set by the history of contacts, not by statics alone. "
            "The paper measures forces inside the pile and reports no wall load."
            % (run.label, _pm(*a), g0, _pm(*b), g1, verdict, diff, err))
    return table, text


def near_tie(run):
    """Table and text: the in-arch fraction under the three support rules."""
    rows, margin, literal, tied = [], [], [], []
    for p in run.points:
        m, lit = mean_sem(p, "in_arch_fraction"), mean_sem(p, "in_arch_fraction_no_margin")
        hf, nt = mean_sem(p, "in_arch_fraction_history_free"), mean_sem(p, "near_tied_fraction")
        rows.append([_gamma(p), _pm(*m), _pm(*lit), _pm(*hf), _pm(*nt)])
        if math.isfinite(m[0]) and math.isfinite(lit[0]):
            margin.append(m[0])
            literal.append(lit[0])
        if math.isfinite(nt[0]):
            tied.append(nt[0])
    table = (["Γ", "in arches (margin, default)", "in arches (literal rule)", "in arches (history-free)",
              "grains with a near tie"], rows)
    if not margin:
        return table, "%s: the support-rule comparison is not available." % run.label
    ratio = [l / m for l, m in zip(literal, margin) if m > 0]
    text = ("%s: which contact pairs count as stable decides the supports, and so the arches. With the near-tie "
            "margin (the default: a pair is stable only if it stays so when its contact points move by one mean "
            "overlap, ~1e-4 d) %s of the grains are in arches; with the literal geometric test (no "
            "margin) %s, %s times as many. A fraction %s of the grains have a pair whose "
            "stability lies inside the margin, decided by the elasticity of the contacts rather than by the "
            "packing's geometry. The history-free column takes the lowest stable pair instead of the earliest, "
            "to show how much the chronology matters. The paper's in-arch fractions carry a systematic "
            "uncertainty of the literal-to-margin size, which its statistics do not show."
            % (run.label, _span(min(margin), max(margin)), _span(min(literal), max(literal)),
               _span(min(ratio), max(ratio), "%.1f") if ratio else "n/a",
               _span(min(tied), max(tied)) if tied else "n/a"))
    return table, text


def species(run):
    """Table and text for a polydisperse run (None for a monodisperse one): psi6 and
    the in-arch fraction of each species, and the mixing index."""
    if not any("in_arch_fraction_large" in p for p in run.points):
        return None, None
    rows = []
    for p in run.points:
        rows.append([_gamma(p), _pm(*mean_sem(p, "psi6_small")), _pm(*mean_sem(p, "psi6_large")),
                     _pm(*mean_sem(p, "in_arch_fraction_small")), _pm(*mean_sem(p, "in_arch_fraction_large")),
                     _pm(*mean_sem(p, "mixing_index"))])
    table = (["Γ", "ψ6 small", "ψ6 large", "in arches, small", "in arches, large",
              "mixing index (1 random, < 1 demixed)"], rows)
    mix = [mean_sem(p, "mixing_index")[0] for p in run.points]
    mix = [m for m in mix if math.isfinite(m)]
    text = ("%s is polydisperse: its species (larger and smaller than the mean diameter) are measured apart. "
            "The mixing index, unlike-neighbour bonds over their number in a random mix, is %s."
            % (run.label, _span(min(mix), max(mix))) if mix else "%s is polydisperse." % run.label)
    return table, text


SIZE_QUANTITIES = (("phi", "φ", "%.4f"), ("psi6", "ψ6", "%.3f"), ("in_arch_fraction", "in-arch fraction", "%.3f"))


def sizes(runs):
    """Table and text: the larger system minus the smaller at every Γ both ran, in sem of the difference."""
    if len(runs) < 2:
        return None, "Only one system size is in this report; N = 512 against N = 2048 needs both runs."
    ordered = sorted(runs, key=lambda r: r.grains)
    small, large = ordered[0], ordered[-1]
    rows, zs = [], []
    for p in large.points:
        q = next((s for s in small.points if math.isclose(s["gamma"], p["gamma"], rel_tol=1e-9)), None)
        if q is None:
            continue
        row = [_gamma(p)]
        for name, _, fmt in SIZE_QUANTITIES:
            a, b = mean_sem(q, name), mean_sem(p, name)
            d, e = b[0] - a[0], math.hypot(a[1], b[1])
            z = d / e if e > 0 else math.nan
            row.append("%s (%s)" % (_pm(d, e, fmt), "%+.1f sem" % z if math.isfinite(z) else "n/a"))
            if math.isfinite(z):
                zs.append((abs(z), name, p["gamma"]))
        rows.append(row)
    table = (["Γ"] + ["Δ %s (%s − %s)" % (label, large.label, small.label) for _, label, _ in SIZE_QUANTITIES],
             rows)
    if not rows:
        return table, "The two sizes share no Γ point."
    big = [z for z in zs if z[0] >= 2]
    text = ("%s against %s at the %s both ran: %s"
            % (large.label, small.label, _points_phrase(len(rows)),
               "every difference is within 2 sem of zero: at these errors the size does not show."
               if not big else "%d of %d differences exceed 2 sem, the largest %.1f sem (%s at Γ = %.2f)."
               % (len(big), len(zs), max(big)[0], max(big)[1], max(big)[2])))
    return table, text


def _stouffer(zs):
    return sum(zs) / math.sqrt(len(zs)) if zs else math.nan


def steady_drift(run):
    """Table and text: phi's change over the window at each steady point (the ensemble
    rules' D ± sem and t, analysis.json convergence.ensemble_drift.phi), each t made a
    normal z with its M - 1 degrees of freedom, and the z combined (Stouffer) over all
    steady points and over those below the paper's Gamma_min (the weak taps)."""
    rows, all_z, weak_z = [], [], []
    g_min = PAPER_GAMMA_MIN.get(run.grains, math.inf)
    for p in run.points:
        e = value(p, "convergence", "ensemble_drift", "phi") or {}
        d, s, t, m = e.get("change"), e.get("change_sem"), e.get("t"), e.get("replicas")
        if value(p, "convergence", "steady") is not True or not all(
                isinstance(x, (int, float)) and math.isfinite(x) for x in (d, s, t)) or not m or m < 2:
            continue
        z = normal_quantile(min(max(t_cdf(t, m - 1), 1e-15), 1 - 1e-15))
        all_z.append(z)
        if p["gamma"] < g_min:
            weak_z.append(z)
        rows.append(["%.2f" % p["gamma"], "%+.2g ± %.2g" % (d, s), "%.2f" % t, "%.2f" % z])
    table = (["Γ", "Δφ over the window", "t (M − 1 dof)", "z"], rows)
    if not rows:
        return None, ""
    up = sum(1 for z in all_z if z > 0)
    text = ("%s: φ's change over the analysed window at the %s that are steady, each not a resolved drift (what "
            "steady means under the ensemble rules). It is upward at %d of them. Made normal (each t through its "
            "Student-t CDF with M − 1 degrees of freedom) and combined, Z = Σz/√n = %.1f over all of them"
            % (run.label, _points_phrase(len(rows)), up, _stouffer(all_z)))
    if weak_z:
        zw = _stouffer(weak_z)
        text += (" and %.1f over the %d below the paper's Γ_min (%.2f), the weak taps. " % (zw, len(weak_z), g_min)
                 + ("Together those are a resolved drift (|Z| ≥ 3): φ there still moves, so its value is a bound "
                    "of the steady one, not the steady one." if abs(zw) >= 3 else
                    "Together those are consistent with no drift (|Z| < 3)."))
    else:
        text += "."
    return table, text


def section(runs):
    """The section's blocks."""
    b = [("p", "Written from the data (analysis.json); loads in units of the pile's weight N m g; "
               "%s marks a point that is not steady, whose sem understates its error." % DAGGER)]
    for title, finding in (("Crystallization under taps", crystallization), ("Locked-in stress", wall_loads),
                           ("Arches and the near-tie margin", near_tie)):
        b.append(("h3", title))
        for run in runs:
            table, text = finding(run)
            b.append(("p", text))
            b.append(("table", table))
    b.append(("h3", "Drift left at the steady points"))
    for run in runs:
        table, text = steady_drift(run)
        if table:
            b.append(("p", text))
            b.append(("table", table))
    for run in runs:
        table, text = species(run)
        if table:
            b.append(("h3", "Species (%s)" % run.label))
            b.append(("p", text))
            b.append(("table", table))
    b.append(("h3", "N = 512 against N = 2048"))
    table, text = sizes(runs)
    b.append(("p", text))
    if table:
        b.append(("table", table))
    return b
