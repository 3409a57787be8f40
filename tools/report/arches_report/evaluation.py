"""Runs the claim table (claims.SPECS): picks the points each claim is read at,
leaves out the ones that cannot carry a verdict, reads the number and judges it."""
import math

from . import derived, readers, verdicts
from .claims import BOUND_SPECS, EVERY, FIG3, GAMMA_MIN, LOWEST, LOWEST_VS_GAMMA_MIN, PAPER_BOUNDS, SPECS
from .evidence import Evidence, left_out, unusable

READERS = {**readers.READERS, **derived.READERS}


def each(run, points, unit, inner, *args):
    """READERS[inner] at each point alone, for a claim that must hold at every one of
    them (verdicts.every_*): the items, and the smallest value as the number."""
    items, ev = readers.per_point(run, points, unit, READERS[inner], *args)
    if ev is None:
        return Evidence(missing="no point has the number (%s)" % inner)
    ev.text = "; ".join(item.text for _, item in sorted(items, key=lambda it: it[1].value))  # the smallest first
    return ev


READERS["each"] = each


class Claim:
    """One row of the report: the spec, this run's number and the verdict."""

    def __init__(self, spec, evidence, verdict, reason, cause):
        self.spec, self.evidence, self.verdict, self.reason, self.cause = spec, evidence, verdict, reason, cause
        self.figure, self.statement = spec.figure, spec.statement
        self.number = evidence.text or evidence.missing or "not available"
        # (verdict, reason) of the rule on the number alone, for a claim held back only
        # by a non-steady or one-replica point (verdicts.on_number_alone); None otherwise.
        self.alone = verdicts.on_number_alone(spec, evidence, cause)

    @property
    def range_text(self):
        return verdicts.range_text(self.spec)

    def as_json(self):
        ev = self.evidence
        num = (lambda x: x if isinstance(x, (int, float)) and math.isfinite(x) else None)  # noqa: E731
        return {"key": self.spec.key, "figure": self.figure, "statement": self.statement,
                "quantity": self.spec.quantity, "reads": self.spec.reads, "at": self.spec.at,
                "range": self.range_text, "rule": self.spec.rule, "number": self.number,
                "value": num(ev.value), "sem": num(ev.sem), "sem_between": num(ev.sem_between),
                "sd_between": num(ev.sd_between), "dof": ev.dof, "interval": [num(x) for x in ev.interval],
                "verdict": self.verdict, "reason": self.reason, "unresolved_because": self.cause,
                "on_number_alone": self.alone[0] if self.alone else None}


def points_for(run, at):
    """The points a claim reads, or (None, why) when the run has none."""
    ref, low = run.point_at_gamma_min(), (run.points[0] if run.points else None)
    if at == GAMMA_MIN:
        return ([ref], "") if ref else (None, "no point near Γ_min")
    if at == LOWEST:
        if low is None or low is ref:
            return None, "needs a point below Γ_min"
        return [low], ""
    if at == LOWEST_VS_GAMMA_MIN:
        if low is None or ref is None or low is ref:
            return None, "needs a point below Γ_min"
        return [low, ref], ""
    if at == FIG3:
        shown = [p for p in (low, ref, run.points[-1] if run.points else None) if p is not None]
        return ([p for k, p in enumerate(shown) if p not in shown[:k]], "") if shown else (None, "no points")
    return (list(run.points), "") if run.points else (None, "no points")


def evaluate_spec(run, spec):
    """The Claim of one spec, or None if it does not apply to this run."""
    points, why = points_for(run, spec.at)
    if points is None:
        return Claim(spec, Evidence(missing=why), verdicts.NOT_RESOLVED, "not available: " + why, verdicts.MISSING)
    why_not = left_out(points)
    reasons = [why_not] if why_not else []
    note = ""
    read = lambda pts: READERS[spec.reader[0]](run, pts, spec.unit, *spec.reader[1:])  # noqa: E731
    if spec.at in (EVERY, FIG3):
        # Judged on the usable points; with none (or none that has the number), the
        # number over all is shown, undecided, with the reasons of the points left out.
        usable = [p for p in points if not unusable(p)]
        ev = read(usable) if usable else None
        if ev is not None and not ev.missing:
            if reasons:
                note = "judged on %d of %d points, left out: %s" % (len(usable), len(points), why_not)
            reasons = []
        else:
            ev = read(points)
    else:
        ev = read(points)
    if ev is None:
        return None
    verdict, reason, cause = verdicts.judge(spec, ev, reasons)
    if note and not ev.missing:
        reason += "; " + note
    return Claim(spec, ev, verdict, reason, cause)


def evaluate(run):
    """The list of Claims for one run, in the order of SPECS."""
    return [c for c in (evaluate_spec(run, s) for s in SPECS) if c is not None]


def evaluate_bounds(run):
    """The "in all packings" table: the paper's two readings first, then the others."""
    paper = [s for s in SPECS if s.key in PAPER_BOUNDS]
    return [c for c in (evaluate_spec(run, s) for s in paper + BOUND_SPECS) if c is not None]
