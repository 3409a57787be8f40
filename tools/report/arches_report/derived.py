"""The numbers the claims need that analysis.json does not hold (yet), computed
here once from the figure CSVs and the pooled counts next to it. Each reader
names what the analysis would have to write to make it a plain read; the report
lists them under "What this run did not reproduce".

Same interface as readers.py: (run, points, unit, *args) -> Evidence."""
import math

import numpy as np

from .evidence import CONFIDENCE, Evidence, derived, fin, summary, t_factor
from .readers import at, core_text
from .student_t import normal_quantile

# Top and bottom layers of the <F_n>(depth) profile left out of the bulk: the
# surface bins are partial, the floor layer is pressed by the floor.
EDGE_BINS = 2
POISSON_BLOCKER = ("its error is Poisson on the pooled counts, a lower bound (the spread between taps and "
                   "between replicas is not in it; analysis.json has no per-replica %s)")


def _g(x):
    return "%.3g" % x if fin(x) else "n/a"


def _bulk_profile(run, point):
    t = run.table("fig3a_fn_vs_depth")
    if t is None or not t.has("gamma", "depth", "fn_mean"):
        return None
    d = t.at_gamma(point["gamma"])
    keep = np.isfinite(d["fn_mean"])
    if d.has("contacts"):
        keep &= d["contacts"] > 0
    sem = d["fn_sem"] if d.has("fn_sem") else np.full(d.rows, np.nan)
    x, y, s = d["depth"][keep], d["fn_mean"][keep], sem[keep]
    if len(x) < 2 * EDGE_BINS + 4:
        return None
    return x[EDGE_BINS:-EDGE_BINS], y[EDGE_BINS:-EDGE_BINS], s[EDGE_BINS:-EDGE_BINS]


def depth_line(run, points, unit):
    """Straight line through the bulk of <F_n>(depth): R², slope and the residuals
    in units of the bins' own errors (is a curvature real or noise?).
    analysis.json would need: a per-point fit {slope, slope_sem, r2, rms_residual_over_sem, depth range}."""
    p = points[0]
    prof = _bulk_profile(run, p)
    if prof is None:
        return Evidence(missing="fig3a_fn_vs_depth.csv has fewer than %d bins with contacts at %s"
                        % (2 * EDGE_BINS + 4, at(p)))
    x, y, s = prof
    A = np.column_stack([np.ones_like(x), x])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    resid = y - A @ coef
    ss_res, ss_tot = float(np.sum(resid ** 2)), float(np.sum((y - y.mean()) ** 2))
    r2 = 1 - ss_res / ss_tot if ss_tot > 0 else math.nan
    dof = len(x) - 2
    slope_se = math.sqrt(ss_res / dof * np.linalg.inv(A.T @ A)[1, 1])
    ok = np.isfinite(s) & (s > 0)
    rms = float(np.sqrt(np.mean((resid[ok] / s[ok]) ** 2))) if ok.any() else math.nan
    ev = Evidence(value=r2)
    ev.extra.update(slope=float(coef[1]), slope_se=slope_se, fit_dof=dof, rms=rms)
    ev.text = "R² = %.3f, slope %.3f ± %.3f mg/d, residuals %.2g bin errors (rms), %s, depths %.0f–%.0f d" % (
        r2, coef[1], slope_se, rms, at(p), x.min(), x.max())
    return ev


def depth_difference(run, points, unit):
    """<F_n>(depth) at the lowest Gamma minus at the reference point, bin by bin.
    analysis.json would need: the per-bin difference with its between-replica sem."""
    low, ref = points
    a, b = _bulk_profile(run, low), _bulk_profile(run, ref)
    if a is None or b is None:
        return Evidence(missing="fig3a_fn_vs_depth.csv lacks the bulk profile at %s or %s" % (at(low), at(ref)))
    n = min(len(a[0]), len(b[0]))
    d = a[1][:n] - b[1][:n]
    e = np.hypot(a[2][:n], b[2][:n])
    dof = min(int(low.get("replicas") or 1), int(ref.get("replicas") or 1)) - 1
    t = t_factor(dof)
    ok = np.isfinite(e)
    k = int(np.argmax(d))
    ev = Evidence(value=float(np.mean(d < 0)), dof=dof)
    ev.extra.update(bins=n, smaller=int(np.sum(d < 0)), smaller_beyond=int(np.sum(ok & (d < -t * e))),
                    larger_beyond=int(np.sum(ok & (d > t * e))), t=t,
                    worst=(float(d[k]), float(e[k]), float(a[0][k])))
    ev.text = ("smaller in %d of %d bins (%d beyond the 95 %% interval); largest excess %+.3f ± %.3f mg at %.1f d "
               "(%s vs %s)" % (ev.extra["smaller"], n, ev.extra["smaller_beyond"], d[k], e[k], a[0][k],
                               at(low), at(ref)))
    return ev


def inarch_maximum(run, points, unit):
    """Where the in-arch fraction peaks, and by how much it stands above both
    ends and above the point nearest Gamma_min.
    analysis.json would need: the Gamma of the maximum with a bootstrap over replicas, as for Gamma_min."""
    series = [(p, summary(p, "in_arch_fraction")) for p in points]
    series = [(p, s) for p, s in series if s is not None and fin(s.mean)]
    ref = run.point_at_gamma_min()
    if len(series) < 3 or ref is None:
        return Evidence(missing="needs the in-arch fraction at 3 points or more")
    k = max(range(len(series)), key=lambda j: series[j][1].mean)
    k_ref = min(range(len(series)), key=lambda j: abs(series[j][0]["gamma"] - ref["gamma"]))

    def excess(i, j):  # series i minus series j, its 95 % half-width
        si, sj = series[i][1], series[j][1]
        diff = derived(lambda x, y: x - y, [si, sj], paired=False)
        return diff.value, t_factor(diff.dof) * diff.sem

    ends = [(side, *excess(k, j)) for side, j in (("low-Γ", 0), ("high-Γ", len(series) - 1)) if j != k]
    away = [(j, *excess(j, k_ref)) for j in range(len(series)) if abs(j - k_ref) > 1]
    p, s = series[k]
    ev = Evidence(value=s.mean, sem=s.sem, sd_between=s.sd_between, dof=s.dof)
    ev.extra.update(interior=0 < k < len(series) - 1, near=abs(k - k_ref) <= 1, ends=ends, gamma=p["gamma"],
                    away=[(series[j][0]["gamma"], d, h) for j, d, h in away], ref_gamma=series[k_ref][0]["gamma"])
    ev.text = "maximum %s at %s (Γ_min point %s); above the end%s by %s (95 %% half-widths)" % (
        core_text(ev, unit), at(p), at(series[k_ref][0]), "s" * (len(ends) > 1),
        ", ".join("%s ± %s" % (_g(e[1]), _g(e[2])) for e in ends))
    return ev


def pdf_peak(run, points, unit, population):
    """Peak over dip of the population's Tr sigma PDF, from the pooled counts.
    analysis.json would need: the peak-to-dip ratio per replica (or the per-replica PDFs)."""
    p = points[0]
    t = run.table("fig7_stress_pdfs")
    if t is None or not t.has("gamma", "population", "x", "count"):
        return Evidence(missing="fig7_stress_pdfs.csv with counts is not there")
    r = t.at_gamma(p["gamma"])
    r = r.where(r["population"] == population)
    if r.rows < 5:
        return Evidence(missing="no %s PDF at %s" % (population, at(p)))
    x, c = r["x"], np.convolve(r["count"], np.ones(3), mode="same")
    near = (x >= 0.5) & (x <= 1.5)
    k = int(np.flatnonzero(near)[np.argmax(c[near])]) if near.any() else 0
    below = (x > 0.1) & (x < x[k])
    if not below.any() or c[k] <= 0:
        return Evidence(missing="no dip below the peak of the %s PDF at %s" % (population, at(p)))
    dip = float(c[below].min())
    ratio = c[k] / dip if dip > 0 else math.inf
    ev = Evidence(value=ratio, sem=ratio * math.sqrt(1 / c[k] + 1 / dip) if dip > 0 else math.nan)
    z = normal_quantile(0.5 + CONFIDENCE / 2)
    ev.interval = (ev.value - z * ev.sem, ev.value + z * ev.sem)
    ev.interval_how = "normal, Poisson counts"
    ev.blocker = POISSON_BLOCKER % "PDF"
    ev.text = "3-bin counts peak at Tr σ/⟨Tr σ⟩ = %.2f, %.2f ± %.2f × the dip below it, at %s" % (
        x[k], ratio, ev.sem, at(p))
    return ev


def _arches_3plus(point):
    counts = point.get("arch_count_by_size") or {}
    taps, n = point.get("taps") or 0, point.get("grains") or 0
    if not counts or not taps or not n:
        return None
    c = sum(v for s, v in counts.items() if int(s) >= 3)
    return c, taps * n


def arches_3plus(run, points, unit):
    """Arches of 3 grains or more per grain per tap, lowest Gamma over Gamma_min.
    analysis.json would need: a per-tap summary arches_3plus_per_tap with replica means."""
    low, ref = points
    a, b = _arches_3plus(low), _arches_3plus(ref)
    if a is None or b is None or b[0] == 0:
        return Evidence(missing="arch_count_by_size, taps or grains missing (or no arch of ≥ 3 at %s)" % at(ref))
    ra, rb = a[0] / a[1], b[0] / b[1]
    ev = Evidence(value=ra / rb - 1.0)
    ev.sem = (ra / rb) * math.sqrt(1 / max(a[0], 1) + 1 / b[0])
    z = normal_quantile(0.5 + CONFIDENCE / 2)
    ev.interval = (ev.value - z * ev.sem, ev.value + z * ev.sem)
    ev.interval_how = "normal, Poisson counts"
    ev.blocker = POISSON_BLOCKER % "count of arches of s ≥ 3"
    ev.text = "%.4f vs %.4f arches of s ≥ 3 per grain per tap (%s vs %s): %s ± %s" % (
        ra, rb, at(low), at(ref), unit(ev.value), unit.size(ev.sem))
    return ev


READERS = {
    "depth_line": depth_line,
    "depth_difference": depth_difference,
    "inarch_maximum": inarch_maximum,
    "pdf_peak": pdf_peak,
    "arches_3plus": arches_3plus,
}
