"""The numbers the claims read from analysis.json, one reader per kind of
quantity (claims.SPECS names them). A reader takes the run, the points the
claim is read at, the claim's Unit and the spec's arguments, and returns an
Evidence (evidence.py), or None if the claim does not apply to this run."""
import math

from .evidence import CONFIDENCE, Evidence, derived, fin, from_summary, summary, with_t_interval
from .run_data import PAPER_GAMMA_MIN, value
from .student_t import normal_quantile


def at(point):
    return "Γ = %.2f" % point["gamma"]


def core_text(ev, unit):
    """"+55.5 % ± 12.4 % (between-replica sd 21.5 %, M = 3)": the number, its
    sem and the spread of the replicas it comes from."""
    if not fin(ev.value):
        return "n/a"
    text = unit(ev.value)
    if fin(ev.sem):
        text += " ± " + unit.size(ev.sem)
    if ev.blocker:
        text += " (%s)" % ev.blocker
    elif fin(ev.sd_between):
        text += " (between-replica sd %s, M = %d)" % (unit.size(ev.sd_between), ev.dof + 1)
    elif fin(ev.sem_between):
        text += " (between-replica sem %s)" % unit.size(ev.sem_between)
    return text


def interior_fraction(run, points, unit):
    gm = run.analysis.get("gamma_min") or {}
    f = value(gm, "interior_fraction")
    if f is None:
        return Evidence(missing="gamma_min.interior_fraction is not in analysis.json (no bootstrap)")
    if len(run.points) < 3:  # an interior minimum needs a point with a neighbour on each side
        return Evidence(missing="needs φ at 3 Γ points or more (the run has %d)" % len(run.points))
    ev = Evidence(value=float(f))
    if gm.get("bootstrap") != "replicas":
        ev.blocker = ("the bootstrap is %r, not over replicas at every point: a point with M = 1 enters with "
                      "its within-chain sem, a lower bound" % gm.get("bootstrap"))
    ev.text = "interior minimum in %s of the bootstrap replicates (%s); Γ_min = %s" % (
        unit.size(ev.value), gm.get("bootstrap", "?"), _gamma_min_text(gm))
    ev.extra["depth"] = _minimum_depth(run, gm)
    return ev


def _gamma_min_text(gm):
    v, u = value(gm, "value"), value(gm, "uncertainty")
    if v is None:
        return "n/a"
    return "%.2f ± %.2f (%s)" % (v, u if u is not None else math.nan, gm.get("method", "?"))


def _minimum_depth(run, gm):
    """How far φ at the analysis's lowest point lies below the lower end, and the
    spread of φ between replicas there: the effect and the noise the reason names."""
    k = gm.get("nearest_point")
    raw = run.analysis.get("points", [])
    if not isinstance(k, int) or not 0 <= k < len(raw) or len(run.points) < 3:
        return None
    ends = [summary(run.points[0], "phi"), summary(run.points[-1], "phi")]
    lowest = summary(raw[k], "phi")
    if None in ends or lowest is None:
        return None
    ev = derived(lambda a, b, c: min(a, b) - c, ends + [lowest], paired=False)
    return {"depth": ev.value, "sd": lowest.sd_between, "gamma": raw[k]["gamma"]}


def gamma_min_ratio(run, points, unit):
    paper = PAPER_GAMMA_MIN.get(run.grains)
    if paper is None:
        return None  # the paper gives Gamma_min for N = 512 and 2048 only
    gm = run.analysis.get("gamma_min") or {}
    v, u = value(gm, "value"), value(gm, "uncertainty")
    if v is None:
        return Evidence(missing="gamma_min.value is null")
    # The uncertainty is half the central 68 % range of the bootstrap: one sd.
    z = normal_quantile(0.5 + CONFIDENCE / 2)
    ev = Evidence(value=v / paper, sem=(u / paper) if u is not None else math.nan)
    if fin(ev.sem):
        ev.interval = (ev.value - z * ev.sem, ev.value + z * ev.sem)
        ev.interval_how = "normal, ±%.2f × the bootstrap uncertainty" % z
    if gm.get("method") != "parabola_ln_gamma":
        ev.blocker = ("Γ_min is a grid point (method %r): its ± %.2f is half the grid step, not an error"
                      % (gm.get("method"), u if u is not None else math.nan))
    elif gm.get("bootstrap") != "replicas":
        ev.blocker = "the bootstrap of Γ_min is %r, not over replicas: its uncertainty is a lower bound" % gm.get(
            "bootstrap")
    ev.text = "Γ_min = %s, %s × the paper's %.2f" % (_gamma_min_text(gm), unit(ev.value), paper)
    return ev


def largest_arch(run, points, unit):
    found = [(p["largest_arch"], p["gamma"]) for p in points if p.get("largest_arch") is not None]
    if not found:
        return Evidence(missing="largest_arch is not in analysis.json")
    n, g = max(found)
    taps = sum(int(p.get("taps") or 0) for p in points)
    ev = Evidence(value=float(n))
    ev.text = "largest arch: %d grains (at Γ = %.2f), over %d taps at %d point%s" % (
        n, g, taps, len(points), "s" * (len(points) > 1))
    ev.extra.update(taps=taps, gamma=g)
    return ev


def packing_max(run, points, unit, name, floor_name, floor_gates=True):
    """The largest |value| of any packing (summary min/max over every tap and
    replica) over the points, with the noise floor of the same contacts.
    floor_gates: the floor is the mean of the quantity for isotropic normals (the
    eigenvalue deviator, biased upwards), so a floor above the bound leaves the
    bound unmeasurable; the signed (F_zz - F_xx)/Tr F is unbiased and only shows it."""
    rows = []
    for p in points:
        s = summary(p, name)
        if s is not None and fin(s.min, s.max):
            floor = summary(p, floor_name) if floor_name else None
            rows.append((max(abs(s.min), abs(s.max)), p, s, floor.mean if floor else math.nan))
    if not rows:
        return Evidence(missing="%s.min/.max are not in analysis.json" % name)
    worst, p, s, _ = max(rows, key=lambda r: r[0])
    floors = [r[3] for r in rows if fin(r[3])]
    taps = sum(r[2].taps for r in rows)
    ev = Evidence(value=worst)
    floor = max(floors) if floors else math.nan
    ev.extra.update(floor=floor if floor_gates else math.nan, floor_shown=floor, gamma=p["gamma"], taps=taps,
                    mean=s.mean)
    ev.text = "largest |value| of %d packings: %s (%s; mean there %s)" % (taps, unit.size(worst), at(p),
                                                                          unit(s.mean))
    if floors:
        ev.text += "; noise floor up to %s" % unit.size(max(floors))
    return ev


def relative(run, points, unit, a, b, c):
    """(a - b) / c at one point (a / b - 1 when c is b), paired over its replicas."""
    p = points[0]
    if c == b:
        ev = derived(lambda x, y: x / y - 1.0, [summary(p, a), summary(p, b)], paired=True)
    else:
        ev = derived(lambda x, y, z: (x - y) / z, [summary(p, a), summary(p, b), summary(p, c)], paired=True)
    if not ev.missing:
        ev.text = core_text(ev, unit) + " at " + at(p)
    return ev


def per_point(run, points, unit, reader, *args):
    """reader(run, [p], unit, *args) at each point alone: the ("at Γ = x", Evidence) items
    that have a number, and an Evidence that is the smallest item's with the items in
    extra["items"] (None if no point has one). For claims that must hold at every point
    (verdicts.every_*); the caller writes the text."""
    items = []
    for p in points:
        ev = reader(run, [p], unit, *args)
        if ev is not None and not ev.missing:
            items.append(("at " + at(p), ev))
    if not items:
        return items, None
    low = min(items, key=lambda it: it[1].value)[1]
    ev = Evidence(value=low.value, sem=low.sem, sem_between=low.sem_between, sd_between=low.sd_between,
                  dof=low.dof, interval=low.interval, interval_how=low.interval_how, extra=dict(low.extra))
    ev.extra["items"] = items
    return items, ev


def relative_every(run, points, unit, a, b, c):
    """(a - b) / c at each point, for a claim the paper makes over the whole sweep
    (a figure against Γ): every point's number, judged one by one (verdicts.every_interval)."""
    items, ev = per_point(run, points, unit, relative, a, b, c)
    if ev is None:
        return Evidence(missing="%s, %s not in analysis.json" % (a, b))
    (lo_label, lo), (hi_label, hi) = min(items, key=lambda it: it[1].value), max(items, key=lambda it: it[1].value)
    ev.text = ("%s %s" % (core_text(lo, unit), lo_label) if len(items) == 1 else
               "from %s %s to %s %s (%d points)" % (core_text(lo, unit), lo_label, core_text(hi, unit), hi_label,
                                                    len(items)))
    return ev


def relative_between(run, points, unit, name):
    """name(lowest) / name(reference) - 1: two points, independent depositions."""
    low, ref = points
    sl, sr = summary(low, name), summary(ref, name)
    ev = derived(lambda x, y: x / y - 1.0, [sl, sr], paired=False)
    if not ev.missing:
        ev.text = "%s %.3g vs %.3g (%s vs %s): %s" % (name, sl.mean, sr.mean, at(low), at(ref), core_text(ev, unit))
    return ev


def alpha(run, points, unit, population):
    """The tail exponent and its bootstrap interval, as the analysis fitted them."""
    p = points[0]
    fit = value(p, "tail_fits", population) or {}
    if not fit.get("valid"):
        need = run.parameter("tail", "min_tail_samples")
        return Evidence(missing="no valid tail fit of %s at %s (fewer than %s tail forces)" % (
            population, at(p), need if need is not None else "the minimum of"))
    a = value(fit, "stretched_exponential", "alpha")
    lo, hi = (fit.get("alpha_interval") or [None, None])[:2]
    ev = Evidence(value=a if a is not None else math.nan)
    conf = run.parameter("tail", "confidence", default=CONFIDENCE)
    if lo is not None and hi is not None:
        ev.interval = (float(lo), float(hi))
        ev.interval_how = "the analysis's bootstrap over taps in blocks of %s" % fit.get("block_length", "?")
        if abs(conf - CONFIDENCE) > 1e-9:  # the analysis was run with another confidence: say so
            ev.interval_how += ", at %g %% confidence" % (100 * conf)
    ev.text = ("α = %s [%s, %s], best by AIC: %s, %d tail forces of the pooled replicas (no per-replica α in "
               "analysis.json, so no between-replica error), at %s" % (
                   unit(ev.value), unit(ev.interval[0]), unit(ev.interval[1]), fit.get("best_by_aic", "?"),
                   int(fit.get("tail_samples") or 0), at(p)))
    return ev


def summaries(run, points, unit, *names):
    """Each named summary at each point, for a claim that must hold at all of them."""
    items = []
    for p in points:
        for name in names:
            s = summary(p, name)
            if s is not None and fin(s.mean):
                items.append(("%s at %s" % (name, at(p)), from_summary(s)))
    if not items:
        return Evidence(missing="%s not in analysis.json" % ", ".join(names))
    worst_label, worst = min(items, key=lambda it: it[1].value)
    ev = with_t_interval(Evidence(value=worst.value, sem=worst.sem, sd_between=worst.sd_between, dof=worst.dof))
    ev.extra["items"] = items
    ev.text = "smallest: %s = %s" % (worst_label, core_text(worst, unit))
    return ev


READERS = {
    "interior_fraction": interior_fraction,
    "gamma_min_ratio": gamma_min_ratio,
    "largest_arch": largest_arch,
    "packing_max": packing_max,
    "relative": relative,
    "relative_every": relative_every,
    "relative_between": relative_between,
    "alpha": alpha,
    "summaries": summaries,
}
