"""The verdict rules: from a claim's Evidence to "reproduced", "not reproduced"
or "not resolved", with the reason in numbers.

Before any rule: a claim is "not resolved" if its number is missing, if a point
it reads is not steady (convergence.steady) or has one replica (its sem is a
lower bound), or if its error is otherwise only a lower bound (Evidence.blocker).
Then (docs/reproduction.md, "How the report judges the paper's claims"):

  interval            the 95 % interval (Student-t with the replicas' dof, or the
                      analysis's bootstrap) inside the range: reproduced; wholly
                      outside: not reproduced; across an edge: not resolved.
  max_below/at_most   "in all packings": the largest per-packing value below the
                      bound: reproduced; at or above: not reproduced; the noise
                      floor at or above the bound: not resolved.
  every_interval      "always", or a claim over the Γ a figure plots: the interval
                      rule at every point (and population); one outside: not
                      reproduced; all inside: reproduced.
  every_line          the line rule at each Γ a figure shows, the same way.
  bootstrap_fraction  a share of bootstrap replicates >= the range's lower end:
                      reproduced; <= 1 - it: not reproduced.
  line, every_bin_below, interior_maximum: the curve shapes (see each)."""
import math
from .evidence import CONFIDENCE, fin, list_reasons, t_factor

REPRODUCED, NOT_REPRODUCED, NOT_RESOLVED = "reproduced", "not reproduced", "not resolved"
VERDICTS = (REPRODUCED, NOT_REPRODUCED, NOT_RESOLVED)

LINE_CURVED_R2 = 0.9        # below it, and with residuals beyond ...
LINE_CURVED_RESIDUALS = 2.0  # ... this many bin errors (rms), the profile is not a line


# Why a claim is not resolved (for "What this run can and cannot show").
MISSING, POINTS, LOWER_BOUND, ERRORS = "missing", "points", "lower bound", "errors"


def judge(spec, ev, point_reasons):
    """(verdict, reason, cause) of one claim; cause is None when decided."""
    if ev.missing:
        return NOT_RESOLVED, "not available: " + ev.missing, MISSING
    if point_reasons:
        return NOT_RESOLVED, list_reasons(point_reasons), POINTS
    if ev.blocker:
        return NOT_RESOLVED, ev.blocker + ": no verdict on it", LOWER_BOUND
    verdict, reason = RULES[spec.rule](ev, spec)
    return verdict, reason, (ERRORS if verdict == NOT_RESOLVED else None)


def on_number_alone(spec, ev, cause):
    """What the rule says of the number when the only obstacle is a point that is
    not steady or has one replica (cause POINTS): (verdict, reason), else None.

    It is not a verdict. A point whose replicas still drift has an error bar
    that understates its uncertainty, so this reading shows where the number
    stands, and which claims the next taps could decide, without deciding them."""
    if cause != POINTS or ev.missing or ev.blocker:
        return None
    return RULES[spec.rule](ev, spec)


def range_text(spec):
    """The range or bound as the report's table shows it."""
    u = spec.unit
    if spec.rule == "interior_maximum":
        return "interior, next to Γ_min"
    if spec.rule == "max_at_most":
        return "≤ %s" % u.size(spec.range[1])
    if spec.rule in ("bootstrap_fraction", "line"):
        return "≥ %s" % u.size(spec.range[0])
    return u.range(*spec.range)


def _inside(a, b, lo, hi):
    return (lo is None or a >= lo) and (hi is None or b <= hi)


def _outside(a, b, lo, hi):
    return (lo is not None and b < lo) or (hi is not None and a > hi)


def interval_rule(ev, spec):
    lo, hi = spec.range
    u = spec.unit
    a, b = ev.interval
    if not fin(a, b):
        return NOT_RESOLVED, "no interval: the error of %s is undefined" % u(ev.value)
    itv = "the %g %% interval [%s, %s] (%s)" % (100 * CONFIDENCE, u(a), u(b), ev.interval_how)
    rng = u.range(lo, hi)
    if _inside(a, b, lo, hi):
        return REPRODUCED, "%s lies inside the range %s" % (itv, rng)
    if _outside(a, b, lo, hi):
        return NOT_REPRODUCED, "%s lies outside the range %s" % (itv, rng)
    edges = [e for e in (lo, hi) if e is not None and a < e < b]
    if len(edges) == 2:
        return NOT_RESOLVED, "%s is wider than the range %s" % (itv, rng) + _spread(ev, u)
    e = edges[0]
    half = b - ev.value if e > ev.value else ev.value - a
    return NOT_RESOLVED, ("%s crosses the edge %s of the range %s: its half-width %s > the distance %s of %s "
                          "from the edge" % (itv, u(e), rng, u.size(half), u.size(e - ev.value), u(ev.value))
                          + _spread(ev, u))


def _spread(ev, u):
    if fin(ev.sd_between):
        return " (between-replica sd %s)" % u.size(ev.sd_between)
    return ""


def _max_rule(ev, spec, strict):
    bound = spec.range[1]
    u = spec.unit
    floor = ev.extra.get("floor")
    if fin(floor) and floor >= bound:
        return NOT_RESOLVED, ("the noise floor √(π/(4 N_c)) = %s ≥ the bound %s: isotropic contact normals alone "
                              "would exceed it" % (u.size(floor), u.size(bound)))
    where = "at Γ = %.2f" % ev.extra["gamma"] if "gamma" in ev.extra else ""
    below = ev.value < bound if strict else ev.value <= bound
    op = ("<" if strict else "≤") if below else ("≥" if strict else ">")
    text = "the largest value of the %d packings, %s (%s), %s %s" % (
        ev.extra.get("taps", 0), u.size(ev.value), where, op, u.size(bound))
    shown = ev.extra.get("floor_shown")
    if fin(shown):
        text += "; noise floor %s" % u.size(shown)
    return (REPRODUCED if below else NOT_REPRODUCED), text


def max_below(ev, spec):
    return _max_rule(ev, spec, strict=True)


def max_at_most(ev, spec):
    return _max_rule(ev, spec, strict=False)


def _at_every(ev, spec, rule):
    """rule at each of ev.extra["items"]: not reproduced if it is so anywhere, else not
    resolved if it is so anywhere, else reproduced; with the results, case by case."""
    results = []
    for label, item in ev.extra["items"]:
        if item.blocker:
            results.append((NOT_RESOLVED, "%s: %s" % (label, item.blocker)))
        else:
            v, r = rule(item, spec)
            results.append((v, "%s: %s" % (label, r)))
    for verdict in (NOT_REPRODUCED, NOT_RESOLVED):
        hits = [r for v, r in results if v == verdict]
        if hits:
            return verdict, list_reasons(hits, at_most=2, noun="case"), results
    return REPRODUCED, "", results


def every_interval(ev, spec):
    verdict, reason, results = _at_every(ev, spec, interval_rule)
    if verdict != REPRODUCED:
        return verdict, reason
    # All inside: name the case nearest an edge of the range, the one the verdict hangs on.
    lo, hi = spec.range
    margin = lambda item: min(item.interval[0] - lo if lo is not None else math.inf,  # noqa: E731
                              hi - item.interval[1] if hi is not None else math.inf)
    k = min(range(len(results)), key=lambda i: margin(ev.extra["items"][i][1]))
    text = "at all %d: the 95 %% intervals lie %s" % (len(results), spec.unit.range(*spec.range))
    return REPRODUCED, text + ("; nearest an edge, %s" % results[k][1] if len(results) > 1 else ": " + results[k][1])


def every_line(ev, spec):
    verdict, reason, results = _at_every(ev, spec, line)
    return verdict, reason if verdict != REPRODUCED else "; ".join(r for _, r in results)


def bootstrap_fraction(ev, spec):
    need = spec.range[0]
    u = spec.unit
    share = "an interior minimum in %s of the bootstrap replicates" % u.size(ev.value)
    if ev.value >= need:
        return REPRODUCED, "%s ≥ %s" % (share, u.size(need))
    if ev.value <= 1 - need:
        return NOT_REPRODUCED, "%s ≤ %s" % (share, u.size(1 - need))
    reason = "%s, between %s and %s" % (share, u.size(1 - need), u.size(need))
    d = ev.extra.get("depth")
    if d and fin(d["depth"]):
        reason += ("; the lowest φ (Γ = %.2f) lies %.3g below the lower end, between-replica sd of φ there %.3g"
                   % (d["gamma"], d["depth"], d["sd"]))
    return NOT_RESOLVED, reason


def line(ev, spec):
    r2, x = ev.value, ev.extra
    slope_lo = x["slope"] - t_factor(x["fit_dof"]) * x["slope_se"]
    slope_hi = x["slope"] + t_factor(x["fit_dof"]) * x["slope_se"]
    if r2 >= spec.range[0] and slope_lo > 0:
        return REPRODUCED, "R² = %.3f ≥ %g and the slope's 95 %% interval [%.3g, %.3g] mg/d > 0" % (
            r2, spec.range[0], slope_lo, slope_hi)
    if slope_hi < 0:
        return NOT_REPRODUCED, "the slope's 95 %% interval [%.3g, %.3g] mg/d < 0" % (slope_lo, slope_hi)
    if r2 < LINE_CURVED_R2 and fin(x["rms"]) and x["rms"] > LINE_CURVED_RESIDUALS:
        return NOT_REPRODUCED, "R² = %.3f < %g with residuals of %.2g bin errors (rms) > %g: curved" % (
            r2, LINE_CURVED_R2, x["rms"], LINE_CURVED_RESIDUALS)
    if r2 >= spec.range[0]:
        return NOT_RESOLVED, "the slope's 95 %% interval [%.3g, %.3g] mg/d includes 0" % (slope_lo, slope_hi)
    if fin(x["rms"]) and x["rms"] > LINE_CURVED_RESIDUALS:
        # Residuals beyond the noise, but R² between the two thresholds: bent, not clearly curved.
        return NOT_RESOLVED, ("R² = %.3f, between %g and %g, with residuals of %.2g bin errors (rms) > %g: bent "
                              "beyond the noise, but not below R² = %g" % (r2, LINE_CURVED_R2, spec.range[0], x["rms"],
                                                                           LINE_CURVED_RESIDUALS, LINE_CURVED_R2))
    return NOT_RESOLVED, "R² = %.3f < %g, but the residuals are %.2g bin errors (rms), within the noise" % (
        r2, spec.range[0], x["rms"])


def every_bin_below(ev, spec):
    x = ev.extra
    n = x["bins"]
    d, e, depth = x["worst"]
    if x["larger_beyond"]:
        return NOT_REPRODUCED, "%d of %d bins larger beyond the 95 %% interval (largest %+.3g ± %.3g mg at %.1f d)" % (
            x["larger_beyond"], n, d, e, depth)
    if x["smaller"] == n and 2 * x["smaller_beyond"] >= n:
        return REPRODUCED, "smaller in all %d bins, %d beyond the 95 %% interval (t_%d = %.2f)" % (
            n, x["smaller_beyond"], ev.dof, x["t"])
    return NOT_RESOLVED, ("smaller in %d of %d bins, %d beyond the 95 %% interval; the largest excess %+.3g mg "
                          "(at %.1f d) is within its half-width %.3g" % (x["smaller"], n, x["smaller_beyond"], d,
                                                                       depth, x["t"] * e))


def _g(x):
    return "%.3g" % x if fin(x) else "n/a"


def interior_maximum(ev, spec):
    x = ev.extra
    away = [(g, d, h) for g, d, h in x["away"] if fin(d, h) and d > h]
    if away:
        g, d, h = away[0]
        return NOT_REPRODUCED, ("Γ = %.2f, away from Γ_min, lies %.3g above the Γ_min point (Γ = %.2f), beyond "
                                "the 95 %% half-width %.3g" % (g, d, x["ref_gamma"], h))
    ends = "; ".join("%s above the %s end (95 %% half-width %s)" % (_g(d), side, _g(h)) for side, d, h in x["ends"])
    if x["interior"] and x["near"] and all(fin(d, h) and d > h for _, d, h in x["ends"]):
        return REPRODUCED, "interior maximum next to Γ_min: " + ends
    where = "interior" if x["interior"] else "an end of the Γ range"
    return NOT_RESOLVED, ("the maximum %.3g at Γ = %.2f is %s%s, %s; no point away from Γ_min (Γ = %.2f) lies above "
                          "it beyond the 95 %% half-width" % (ev.value, x["gamma"], where,
                                                             "" if x["near"] else ", not next to Γ_min", ends,
                                                             x["ref_gamma"]) + _spread(ev, spec.unit))


RULES = {
    "interval": interval_rule,
    "max_below": max_below,
    "max_at_most": max_at_most,
    "every_interval": every_interval,
    "bootstrap_fraction": bootstrap_fraction,
    "line": line,
    "every_line": every_line,
    "every_bin_below": every_bin_below,
    "interior_maximum": interior_maximum,
}
