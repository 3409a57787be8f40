"""What a claim is judged on: a number read from analysis.json with its error,
the points it comes from, and whether those points can carry a verdict.

Errors are the analysis's (docs/outputs.md): with M >= 2 replicas a summary's
sem is max(between-replica, within-chain) and its dof is M - 1; with M = 1 the
sem is the within-chain one and "sem_is_lower_bound" is true. The one number
this module computes is a function of several summaries that analysis.json
does not hold (a ratio, a difference over a third): derived(), and only it."""
import math
from dataclasses import dataclass, field

from .run_data import value
from .student_t import two_sided

CONFIDENCE = 0.95   # of every interval a verdict reads (two-sided)
NAN = math.nan


def fin(*xs):
    return all(isinstance(x, (int, float)) and math.isfinite(x) for x in xs)


def _num(x):
    try:
        return float(x) if x is not None else NAN
    except (TypeError, ValueError):
        return NAN


@dataclass
class Summary:
    """One analysis.json summary ({"mean", "sem", ..., "replica_means"})."""
    mean: float
    sem: float
    sem_between: float = NAN
    sem_within: float = NAN
    dof: int = 0
    replicas: int = 1
    lower_bound: bool = True
    replica_means: list = field(default_factory=list)
    min: float = NAN
    max: float = NAN
    taps: int = 0

    @property
    def sd_between(self):
        """The spread of the replica means (sem_between = sd / sqrt(M); the sd
        itself is not in analysis.json)."""
        return self.sem_between * math.sqrt(self.replicas) if fin(self.sem_between) else NAN


def summary(point, name):
    """The summary `name` of a point: point[name], point["slab_means"][name], or
    (version 1) point[name + "_mean"] / [name + "_sem"]; None if absent."""
    d = point.get(name) if point else None
    if not isinstance(d, dict):
        d = value(point or {}, "slab_means", name)
    if isinstance(d, dict) and "mean" in d:
        reps = int(d.get("replicas") or 1)
        return Summary(mean=_num(d.get("mean")), sem=_num(d.get("sem")), sem_between=_num(d.get("sem_between")),
                       sem_within=_num(d.get("sem_within")), dof=int(d.get("dof") or 0), replicas=reps,
                       lower_bound=bool(d.get("sem_is_lower_bound", reps < 2)),
                       replica_means=[_num(m) for m in d.get("replica_means") or []],
                       min=_num(d.get("min")), max=_num(d.get("max")), taps=int(d.get("taps") or 0))
    if point and name + "_mean" in point:
        return Summary(mean=_num(point.get(name + "_mean")), sem=_num(point.get(name + "_sem")))
    return None


@dataclass
class Evidence:
    """A number, its error and its interval, as a rule (verdicts.py) reads them."""
    value: float = NAN
    sem: float = NAN
    sem_between: float = NAN
    sd_between: float = NAN
    dof: int = 0
    interval: tuple = (NAN, NAN)
    interval_how: str = ""     # how the CONFIDENCE interval was made, e.g. "Student-t, t_2 = 4.30"
    blocker: str = ""          # why no decided verdict can rest on it, e.g. a lower-bound error ("" if none)
    text: str = ""             # the number as the report shows it
    missing: str = ""          # why there is no number ("" if there is one)
    extra: dict = field(default_factory=dict)   # what a particular rule needs beyond this


def t_factor(dof):
    return two_sided(CONFIDENCE, dof) if dof and dof >= 1 else NAN


def with_t_interval(ev):
    """ev with the Student-t interval value ± t_dof sem (dof = M - 1)."""
    t = t_factor(ev.dof)
    if fin(ev.value, ev.sem, t):
        ev.interval = (ev.value - t * ev.sem, ev.value + t * ev.sem)
        ev.interval_how = "Student-t, t_%d = %.2f" % (ev.dof, t)
    return ev


def from_summary(s):
    """The Evidence of one summary: its mean, sem and Student-t interval."""
    ev = Evidence(value=s.mean, sem=s.sem, sem_between=s.sem_between, sd_between=s.sd_between, dof=s.dof)
    if s.lower_bound or s.replicas < 2:
        ev.blocker = "M = %d: the sem %.3g is the within-chain one, a lower bound" % (s.replicas, s.sem)
    return with_t_interval(ev)


def _partials(fn, means):
    out = []
    for k, m in enumerate(means):
        h = 1e-6 * max(abs(m), 1e-12)
        up, dn = list(means), list(means)
        up[k], dn[k] = m + h, m - h
        out.append((fn(*up) - fn(*dn)) / (2 * h))
    return out


def _propagated(grads, errors):
    return math.sqrt(sum((g * e) ** 2 for g, e in zip(grads, errors))) if fin(*grads, *errors) else NAN


def derived(fn, summaries, paired):
    """The Evidence of fn(mean_1, ..., mean_n), a number analysis.json does not hold.

    paired (the summaries are of one point, replica r of each from the same
    deposition): the between-replica error is the spread of fn over the
    replicas, fn(m_1r, ..., m_nr), which keeps the correlation between the
    quantities (MSC and non-MSC forces of one pile move together); the
    within-chain part is propagated from the sem_within's as independent; sem =
    the larger, dof = M' - 1 over the M' replicas where every quantity exists,
    as the analysis does for one quantity. Not paired (different points,
    independent depositions): the sems are propagated, dof = the smallest."""
    if any(s is None for s in summaries):
        return Evidence(missing="not in analysis.json")
    means = [s.mean for s in summaries]
    if not fin(*means):
        return Evidence(missing="undefined (a mean is null in analysis.json)")
    try:
        v = fn(*means)
        grads = _partials(fn, means)
    except ZeroDivisionError:
        return Evidence(missing="undefined (division by zero)")
    ev = Evidence(value=v)
    if paired:
        per_replica = []
        for ms in zip(*[s.replica_means for s in summaries]):
            if fin(*ms):
                try:
                    per_replica.append(fn(*ms))
                except ZeroDivisionError:
                    pass
        m = len(per_replica)
        within = _propagated(grads, [s.sem_within if fin(s.sem_within) else s.sem for s in summaries])
        if m >= 2:
            mu = sum(per_replica) / m
            ev.sd_between = math.sqrt(sum((x - mu) ** 2 for x in per_replica) / (m - 1))
            ev.sem_between = ev.sd_between / math.sqrt(m)
            ev.sem = max(ev.sem_between, within) if fin(within) else ev.sem_between
            ev.dof = m - 1
        else:
            ev.sem = _propagated(grads, [s.sem for s in summaries])
    else:
        ev.sem = _propagated(grads, [s.sem for s in summaries])
        ev.sem_between = _propagated(grads, [s.sem_between for s in summaries])
        ev.dof = min(s.dof for s in summaries)
    low = [s for s in summaries if s.lower_bound or s.replicas < 2]
    if low or ev.dof < 1:
        ev.blocker = "M = %d: the sem is within-chain only, a lower bound" % min(s.replicas for s in summaries)
    return with_t_interval(ev)


# ---- can a point carry a verdict? ----

def _worst_part(point):
    """The most telling part of convergence.reason (the analysis's words): the
    part naming the largest R-hat, with the count of the others."""
    conv = point.get("convergence") or {}
    parts = [p for p in str(conv.get("reason") or "").split("; ") if p]
    if not parts:
        return "convergence.steady is false"
    if conv.get("rule") in ("ensemble-no-resolved-drift", "ensemble-stationary",
                            "each-replica-stationary"):  # R-hat is not the rule
        return parts[0] + (" (and %d more)" % (len(parts) - 1) if len(parts) > 1 else "")
    rhat = {k: v for k, v in (conv.get("rhat") or {}).items() if v is not None}
    limit = conv.get("max_rhat")
    worst = max(rhat, key=rhat.get) if rhat else None
    pick = next((p for p in parts if worst and p.startswith("R-hat of %s " % worst)), parts[0])
    if worst and limit is not None and rhat[worst] >= limit:
        pick = "R-hat of %s %.3g >= %g" % (worst, rhat[worst], limit)
    return pick + (" (and %d more)" % (len(parts) - 1) if len(parts) > 1 else "")


def unusable(point):
    """Why a point cannot carry a decided verdict ("" if it can): not steady
    (convergence.steady, with the analysis's reason), or one replica (its sem is a
    lower bound)."""
    g = "Γ = %.2f" % point.get("gamma", NAN)
    conv = point.get("convergence")
    if not isinstance(conv, dict):
        return "point %s has no convergence report (analysis.json version < 2)" % g
    reasons = []
    if conv.get("steady") is not True:
        reasons.append("point %s not steady: %s" % (g, _worst_part(point)))
    m = int(point.get("replicas") or 1)
    if m < 2:
        reasons.append("point %s has M = %d replica: its errors are lower bounds (within-chain only)" % (g, m))
    return "; ".join(reasons)


def left_out(points):
    """Why these points cannot carry a verdict, in one phrase ("" if all can): one
    point's reason in full; for several, their Γ and the first one's reason (each
    point's failing test is in the report's table "Replicas and convergence")."""
    bad = [(p, r) for p, r in ((p, unusable(p)) for p in points) if r]
    if len(bad) <= 1:
        return bad[0][1] if bad else ""
    return ("%d points cannot carry a verdict (Γ = %s; each point's failing test is in the table "
            "“Replicas and convergence”); the first, %s"
            % (len(bad), ", ".join("%.2f" % p.get("gamma", NAN) for p, _ in bad), bad[0][1]))


def list_reasons(reasons, at_most=3, noun="point"):
    """At most `at_most` reasons joined, with the count of the rest."""
    shown = "; ".join(reasons[:at_most])
    rest = len(reasons) - at_most
    return shown + ("; and %d more %s%s" % (rest, noun, "s" * (rest > 1)) if rest > 0 else "")
