"""report.md and report.html: the replicas and convergence of each run, what
the run can and cannot show, the claim table, the "in all packings" bounds,
what the run did not reproduce, and the figures. Both formats are built from
the same list of blocks."""
import html
import math
import os

from . import model_findings
from . import verdicts as V
from .captions import captions
from .claims import PAPER_BOUNDS
from .evidence import CONFIDENCE, fin, t_factor, unusable
from .run_data import value
from .units import PERCENT

VERDICT_MARK = {V.REPRODUCED: "reproduced", V.NOT_REPRODUCED: "**not reproduced**", V.NOT_RESOLVED: "not resolved"}
VERDICT_CLASS = {"reproduced": "yes", "not reproduced": "no", "not resolved": "open"}
RHAT_NAMES = ("phi", "coordination", "psi6", "in_arch_fraction")


def _fmt_hours(seconds):
    return "%.1f min" % (seconds / 60) if seconds < 3600 else "%.2f h" % (seconds / 3600)


def _num(x, fmt="%.3g"):
    return fmt % x if isinstance(x, (int, float)) and math.isfinite(x) else "n/a"


def _time_parts(meta):
    """What summary.json says of the run's cost, each number under the name of what it is.
    session_wall_seconds is the wall time of the last `arches run` only (a resumed run's
    earlier sittings are not in it), and a merged run's is a sum over its shards' last
    sittings, which is no wall time at all: a merged run quotes none. cpu_seconds is the
    chains' CPU time, summed (null when a chain's was not counted); without it, the
    chains' own wall clocks (over all their sittings), summed, say what the work took."""
    parts = []
    wall = meta.get("session_wall_seconds")
    if fin(wall) and not meta.get("merged_from"):
        parts.append("wall time of the last sitting %s" % _fmt_hours(wall))
    cpu = meta.get("cpu_seconds")
    if fin(cpu):
        parts.append("CPU time %s (the chains' CPU clocks, summed)" % _fmt_hours(cpu))
        return parts
    chains = [r.get("wall_seconds") for p in meta.get("points") or [] for r in p.get("replicas") or []]
    if chains and fin(*chains):
        parts.append("chain time %s (the chains' wall clocks over all their sittings, summed: CPU time "
                     "was not counted for all of them)" % _fmt_hours(sum(chains)))
    return parts


def run_summary(run):
    """One line per run: size, Gamma points, replicas, taps, wall time if the run recorded it."""
    taps = [p.get("taps", 0) for p in run.points]
    reps = run.replicas()
    parts = ["%s: %d Γ point%s (%s)" % (run.label, len(run.points), "" if len(run.points) == 1 else "s",
                                        ", ".join("%.2f" % p["gamma"] for p in run.points))]
    if reps:
        parts.append("M = %s replica%s per point" % (str(min(reps)) if min(reps) == max(reps)
                                                      else "%d–%d" % (min(reps), max(reps)), "s" * (max(reps) > 1)))
    if taps:
        parts.append("%s recorded taps per point over its replicas (the paper: 500 in one chain, after 500 "
                     "discarded)" % (str(min(taps)) if min(taps) == max(taps) else "%d–%d" % (min(taps), max(taps))))
    parts.extend(_time_parts(run.metadata))
    meta = run.metadata
    if meta.get("scenario") and isinstance(meta.get("scenario"), str):
        parts.append("scenario %s" % meta["scenario"])
    if isinstance(meta.get("jobs"), int):
        parts.append("%d worker thread%s" % (meta["jobs"], "s" if meta["jobs"] != 1 else ""))
    parts.append("directory `%s`" % run.directory)
    return "; ".join(parts)


def grid_choice(runs):
    """A sentence when a larger system ran fewer Γ points than the smallest one:
    which, and why (the design's budget rule, docs/reproduction.md); None otherwise."""
    if len(runs) < 2:
        return None
    ordered = sorted(runs, key=lambda r: r.grains)
    base = ordered[0]
    full = ["%.2f" % p["gamma"] for p in base.points]
    out = []
    for run in ordered[1:]:
        mine = ["%.2f" % p["gamma"] for p in run.points]
        if len(mine) < len(full):
            out.append("%s ran %d of the %d Γ points of %s (Γ = %s): the points that decide the claims, both "
                       "ends of the Γ range and the neighbourhood of both minima, because the full grid at this "
                       "size would cost more than the study's CPU budget (docs/reproduction.md, \"The design\"); "
                       "its claims over the Γ range rest on those points."
                       % (run.label, len(mine), len(full), base.label, ", ".join(mine)))
    return " ".join(out) or None


# ---- the header of the results: replicas, R-hat, the lower-bound caveat ----

def convergence_header(run):
    reps = run.replicas()
    m = min(reps) if reps else 1
    limit = run.parameter("convergence", "max_rhat")
    drift = run.parameter("convergence", "max_drift_sigma")
    steady = run.steady_points()
    text = ("%s: M = %s replica%s per Γ point (independent depositions, each its own chain of taps). "
            % (run.label, m if m == (max(reps) if reps else 1) else "%d–%d" % (m, max(reps)), "s" * (m != 1)))
    if m >= 2:
        text += ("Errors are the analysis's: sem = max(between-replica, within-chain), %g %% intervals Student-t "
                 "with M − 1 = %d degrees of freedom (t = %.2f, i.e. ±%.2f sem). " % (
                     100 * CONFIDENCE, m - 1, t_factor(m - 1), t_factor(m - 1)))
    rule = run.parameter("convergence", "rule") or "replicas-agree"  # analysis.json before the rule was named
    # What the three drift rules ask, each in the words of its test; the rest of the sentence is shared.
    drift_rules = {
        "ensemble-no-resolved-drift":
            ", for φ, coordination, ψ6 and the in-arch fraction, the replicas' mean change over the recorded taps "
            "is not a resolved drift: it is insignificant by a t-test over the M replicas at the normal "
            "probability of %s σ, and not both resolved (its 95 %% interval excludes 0) and larger than the sem "
            "of the point's mean (rule ensemble-no-resolved-drift, analysis.json parameters.convergence; "
            "calibrated on synthetic chains in docs/outputs.md, Convergence)",
        "ensemble-stationary":
            ", for φ, coordination, ψ6 and the in-arch fraction, the replicas' mean change over the recorded taps "
            "is insignificant (a t-test over the M replicas at the normal probability of %s σ) and smaller than "
            "the sem of the point's mean (rule ensemble-stationary, analysis.json parameters.convergence)",
        "each-replica-stationary":
            " every replica's own series of φ, coordination, ψ6 and the in-arch fraction drifts by less than %s σ, "
            "between its first and last quarter and in its slope (rule each-replica-stationary, analysis.json "
            "parameters.convergence)",
    }
    if rule in drift_rules:
        text += ("A point is steady when" + drift_rules[rule] + ": **%d of %d points are steady**. The replicas "
                 "need not agree: chains that crystallize settle into different packings and stay there, so R̂ "
                 "(reported, not required) measures how far apart the deposits end, and the between-replica sem "
                 "carries that spread into every error bar. The table's Δφ is the replicas' mean change of φ over "
                 "the window with its sem: at a steady point it is not resolved with M replicas, which is not "
                 "the same as absent (with M = 4 a drift of three window errors is missed three times in four)."
                 ) % (_num(drift, "%g"), len(steady), len(run.points))
    else:
        text += ("A point is steady when the split-R̂ of φ, coordination, ψ6 and the in-arch fraction over its "
                 "replicas are all below %s and the replica-averaged φ drifts by less than %s σ "
                 "(analysis.json parameters.convergence): **%d of %d points are steady**."
                 % (_num(limit, "%g"), _num(drift, "%g"), len(steady), len(run.points)))
    skip = run.parameter("skip_taps")
    if skip:
        text += " The analysis left out the first %d recorded taps of every chain (parameters.skip_taps)." % skip
    worst = _worst_rhat(run)
    if worst:
        text += " Largest R̂: %.3g (%s at Γ = %.2f)." % worst
    if m < 2:
        text += (" **Caveat: with M = 1 the sem is the within-chain one and only a lower bound** (it misses the "
                 "deposit-to-deposit spread of the level, seen only between replicas), so no claim is decided "
                 "on it: every verdict below that rests on an M = 1 point is “not resolved”.")
    else:
        text += (" Where a summary has only one replica with data (sem_is_lower_bound), its sem is a lower bound "
                 "and no verdict rests on it.")
    return text


def _worst_rhat(run):
    best = None
    for p in run.points:
        for name, r in (value(p, "convergence", "rhat") or {}).items():
            if r is not None and (best is None or r > best[0]):
                best = (r, name, p["gamma"])
    return best


def _phi_drift(point):
    """The replicas' mean change of φ over the window, ± its sem and its t (the ensemble
    rules' test, analysis.json convergence.ensemble_drift.phi): a steady point's drift
    is unresolved, not necessarily absent, and this column shows how far from it."""
    e = value(point, "convergence", "ensemble_drift", "phi") or {}
    d, s, t = e.get("change"), e.get("change_sem"), e.get("t")
    if not all(isinstance(x, (int, float)) and math.isfinite(x) for x in (d, s, t)):
        return ""
    return "%+.2g ± %.2g (t = %.1f)" % (d, s, t)


def convergence_table(run):
    head = (["Γ", "M", "taps"] + ["R̂ %s" % n for n in RHAT_NAMES]
            + ["Δφ over the window (t)", "steady", "why not"])
    rows = []
    for p in run.points:
        rhat = value(p, "convergence", "rhat") or {}
        steady = value(p, "convergence", "steady")
        rows.append(["%.2f" % p["gamma"], str(p.get("replicas", 1)), str(p.get("taps", 0))]
                    + [_num(rhat.get(n)) for n in RHAT_NAMES] + [_phi_drift(p)]
                    + ["yes" if steady else "no", value(p, "convergence", "reason", default="") or
                       ("" if steady else "no convergence report")])
    return head, rows


# ---- what this run can and cannot show ----

def can_and_cannot(run, claims):
    """A paragraph from the data: points steady, verdicts decided, and why the rest are not."""
    n = len(run.points)
    steady = run.steady_points()
    usable = [p for p in run.points if not unusable(p)]
    decided = [c for c in claims if c.verdict != V.NOT_RESOLVED]
    causes = {}
    for c in claims:
        if c.cause:
            causes[c.cause] = causes.get(c.cause, 0) + 1
    out = ["%s: %d of %d Γ points are steady, %d of them with M ≥ 2 replicas: the points a verdict can rest on."
           % (run.label, len(steady), n, len(usable))]
    out.append("%d of the %d claims are decided (%d reproduced, %d not reproduced); %d are not resolved"
               % (len(decided), len(claims), sum(c.verdict == V.REPRODUCED for c in claims),
                  sum(c.verdict == V.NOT_REPRODUCED for c in claims), len(claims) - len(decided)))
    why = []
    if causes.get(V.POINTS):
        why.append("%d because a point they read is not steady or has one replica" % causes[V.POINTS])
    if causes.get(V.LOWER_BOUND):
        why.append("%d because their error is only a lower bound (Poisson on pooled counts, or M = 1)"
                   % causes[V.LOWER_BOUND])
    if causes.get(V.ERRORS):
        why.append("%d because the errors are too large to decide (the 95 %% interval crosses an edge of the "
                   "range, or the noise floor reaches the bound)" % causes[V.ERRORS])
    if causes.get(V.MISSING):
        why.append("%d because the run lacks the number" % causes[V.MISSING])
    out[-1] += (": " + "; ".join(why) + ".") if why else "."
    alone = [c.alone[0] for c in claims if c.alone]
    if alone:
        held = causes.get(V.POINTS, 0)
        rest = held - len(alone)
        out.append("Read on their numbers alone, as if their points were steady, %d of the %d claims held back by a "
                   "point would be %d reproduced, %d not reproduced and %d still undecided by their errors (the last "
                   "column of the table)%s. These readings are not verdicts: a point whose replicas still drift has "
                   "an error bar that understates its uncertainty; they say where the numbers stand and which "
                   "claims more taps could decide."
                   % (len(alone), held, alone.count(V.REPRODUCED), alone.count(V.NOT_REPRODUCED),
                      alone.count(V.NOT_RESOLVED),
                      ("; the other %d have no error to read them with (a lower bound, or Γ_min on a grid point)"
                       % rest) if rest else ""))
    if decided:
        out.append("Decided: %s." % "; ".join("%s “%s”: %s" % (c.figure, c.statement, c.verdict) for c in decided))
    reps = run.replicas()
    if reps and min(reps) >= 2:
        m = min(reps)
        out.append("With M = %d replicas a number must clear the edge of the range by %.2f sem to be decided; more "
                   "replicas narrow that (a smaller t and between-replica sem), more taps do not once the spread "
                   "between replicas dominates." % (m, t_factor(m - 1)))
    if len(steady) < n:
        out.append("The figures show every point, steady or not: a non-steady point's error bar understates its "
                   "uncertainty, and trends through it are not established.")
    taps = [p.get("taps", 0) for p in run.points]
    if taps and max(taps) < 500:
        out.append("At most %d recorded taps per point against the paper's 500: tail exponents and small "
                   "differences are correspondingly less certain." % max(taps))
    return " ".join(out)


# ---- the document ----

METHOD = (
    "Each claim is a row of `tools/report/arches_report/claims.py`: the number it is judged on (read from "
    "analysis.json; the few numbers analysis.json lacks are computed once, in derived.py), where it is read, "
    "the range our reading of the paper's words gives (“roughly 50 %” → 35–65 %, "
    "“about 20 %” → 10–30 %, "
    "“similar” → ±10 %, exponential → α in [0.8, 1.2]) and the rule. Verdicts: **reproduced** — the 95 % "
    "interval of the number (Student-t with the summary's M − 1 degrees of freedom; for tail exponents the "
    "analysis's bootstrap interval) lies inside the range; **not reproduced** — it lies wholly outside; **not "
    "resolved** — it crosses an edge of the range (the reason gives the half-width against the distance), or a "
    "point the claim reads is not steady (convergence.steady; the reason quotes the failing test), or has one replica, or "
    "the error is only a lower bound. For a claim held back only by its points the last column gives the "
    "rule's reading of the number alone, which is provisional and never a verdict. Rule for M = 1: the within-chain sem misses the spread between "
    "depositions, so nothing is called reproduced or not reproduced on it. “In all packings” claims are judged "
    "on the per-packing maximum over every tap and replica of the steady points, not on a mean; a fabric "
    "deviator whose noise floor √(π/(4 N_c)) already reaches the bound is not resolved. Claims over the Γ "
    "range (the minimum of φ, the maximum of the in-arch fraction, Γ_min) need every point steady; claims "
    "“always” are judged on the steady points and name the ones left out.")

BOUNDS_TEXT = (
    "The paper's “deviatoric fabric” is read as (λ1 − λ2)/Tr F of the grain–grain contacts: the eigenvalue "
    "difference is the deviator that does not depend on the axes, and the paper calls it the structural "
    "anisotropy of the packing, which the wall contacts (normal to a wall by construction) would bias. "
    "(F_zz − F_xx)/Tr F has no noise bias but misses F_xz; both are shown with and without the walls, beside "
    "the noise floor √(π/(4 N_c)), the mean (λ1 − λ2)/Tr of N_c isotropic normals. For σ_xz the paper speaks "
    "of the principal directions of the packing's stress from configuration to configuration: the whole "
    "pile's Σ σ_xz / Σ Tr σ; the slab's value is the local one of the slab analyses. Each value is the largest "
    "|value| of any single packing (every tap of every replica).")


def _claim_rows(runs, claim_sets, with_run):
    rows = []
    for run, cs in zip(runs, claim_sets):
        for c in cs:
            statement = ("%s (%s)" % (c.statement, run.label)) if with_run else c.statement
            rows.append([c.figure, statement, c.spec.quantity + " — `%s`, %s" % (c.spec.reads, c.spec.at),
                         c.number, c.range_text + " (" + c.spec.reading + ")", VERDICT_MARK[c.verdict], c.reason,
                         _alone_text(c)])
    return rows


def _alone_text(c):
    """The rule's reading of the number alone (provisional), for a claim held back by its points."""
    if not c.alone:
        return ""
    return "%s (%s)" % (c.alone[0], c.alone[1])


def _bound_rows(runs, bound_sets, with_run):
    rows = []
    for run, cs in zip(runs, bound_sets):
        for c in cs:
            ev = c.evidence
            rows.append([c.spec.quantity + ((" (%s)" % run.label) if with_run else ""),
                         "yes" if c.spec.key in PAPER_BOUNDS else "",
                         PERCENT.size(ev.value) + (" at Γ = %.2f" % ev.extra["gamma"] if "gamma" in ev.extra else ""),
                         PERCENT.size(ev.extra.get("floor_shown", math.nan)), c.range_text,
                         VERDICT_MARK[c.verdict], c.reason])
    return rows


def _not_reproduced(runs, claim_sets):
    items = []
    for run, cs in zip(runs, claim_sets):
        tag = (" (%s)" % run.label) if len(runs) > 1 else ""
        items += ["Not reproduced%s: %s — %s; %s." % (tag, c.statement, c.number, c.reason)
                  for c in cs if c.verdict == V.NOT_REPRODUCED]
        items += ["Not resolved%s: %s — %s." % (tag, c.statement, c.reason)
                  for c in cs if c.verdict == V.NOT_RESOLVED]
    sizes = {r.grains for r in runs}
    for n in (512, 2048):
        if n not in sizes:
            items.append("The N = %d system was not part of this report; run it with the commands of "
                         "docs/reproduction.md and pass both directories to `arches report`." % n)
    items.append("Fig. 1(d), the close-up of one arch with its supporting contacts, is not drawn.")
    items.append("Numbers the report computes because analysis.json does not hold them (each a candidate for "
                 "the analysis): the straight-line fit of ⟨F_n⟩(depth) and the per-bin differences between "
                 "points (fig3a_fn_vs_depth.csv), the Γ of the in-arch maximum, the peak-to-dip ratio of the "
                 "in-arch Tr σ PDF and the count of arches of ≥ 3 grains per tap, the last two with per-replica "
                 "values so that they can carry a between-replica error, and ratios of two slab means with "
                 "their between-replica error.")
    return items


def blocks(runs, figures, claim_sets, bound_sets):
    """The document as a list of (kind, payload)."""
    many = len(runs) > 1
    b = [("h1", "Reproduction report: Carlevaro & Pugnaloni, “Arches and contact forces in a granular pile”")]
    b.append(("p", "Generated by `arches report` from %s." % ", ".join("`%s`" % r.directory for r in runs)))
    b.append(("ul", [run_summary(r) for r in runs]))
    choice = grid_choice(runs)
    if choice:
        b.append(("p", choice))
    for r in runs:
        if r.missing:
            b.append(("p", "%s: missing files (the parts that need them say “not available”): %s."
                      % (r.label, ", ".join(r.missing))))
    b.append(("h2", "Replicas and convergence"))
    for r in runs:
        b.append(("p", convergence_header(r)))
        b.append(("table", convergence_table(r)))
    b.append(("h2", "What this run can and cannot show"))
    for r, cs in zip(runs, claim_sets):
        b.append(("p", can_and_cannot(r, cs)))
    b.append(("h2", "The paper's statements, checked"))
    b.append(("p", METHOD))
    for r in runs:
        note = r.reference_note()
        if note:
            b.append(("p", ("%s: " % r.label if many else "") + note))
    b.append(("table", (["fig.", "the paper's statement", "quantity read (analysis.json), where",
                         "this run's number ± sem (between-replica sd)", "range (our reading)", "verdict", "reason",
                         "on the number alone (provisional: as if its points were steady)"],
                        _claim_rows(runs, claim_sets, many))))
    b.append(("h2", "In all packings: the bounds"))
    b.append(("p", BOUNDS_TEXT))
    b.append(("table", (["measure (per-packing maximum)", "the paper's?", "largest |value|", "noise floor", "bound",
                         "verdict", "reason"], _bound_rows(runs, bound_sets, many))))
    b.append(("h2", "What this run did not reproduce"))
    b.append(("ul", _not_reproduced(runs, claim_sets)))
    b.append(("h2", "What the model says that the paper does not"))
    b.extend(model_findings.section(runs))
    b.append(("h2", "Figures"))
    caps = captions(runs)
    for name in figures:
        files = figures[name]
        png = next((f for f in files if f.endswith(".png")), files[0] if files else None)
        others = [f for f in files if f != png]
        b.append(("figure", (name, png, caps.get(name, name), others)))
    return b


def _md_cell(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def to_markdown(bl, fig_dir_rel):
    out = []
    for kind, x in bl:
        if kind == "h1":
            out.append("# " + x + "\n")
        elif kind == "h2":
            out.append("## " + x + "\n")
        elif kind == "h3":
            out.append("### " + x + "\n")
        elif kind == "p":
            out.append(x + "\n")
        elif kind == "ul":
            out.extend("- " + i for i in x)
            out.append("")
        elif kind == "table":
            head, rows = x
            out.append("| " + " | ".join(_md_cell(h) for h in head) + " |")
            out.append("|" + "---|" * len(head))
            out.extend("| " + " | ".join(_md_cell(c) for c in r) + " |" for r in rows)
            out.append("")
        elif kind == "figure":
            name, png, caption, others = x
            if png:
                out.append("![%s](%s)\n" % (name, os.path.join(fig_dir_rel, png)))
            links = ", ".join("[%s](%s)" % (o.rsplit(".", 1)[-1].upper(), os.path.join(fig_dir_rel, o))
                              for o in others)
            out.append(caption + ((" Also as " + links + ".") if links else "") + "\n")
    return "\n".join(out)


def _inline_html(s):
    s = html.escape(s)
    parts = s.split("**")
    s = "".join(("<b>%s</b>" % p) if k % 2 else p for k, p in enumerate(parts))
    parts = s.split("`")
    return "".join(("<code>%s</code>" % p) if k % 2 else p for k, p in enumerate(parts))


def _html_cell(c):
    cls = VERDICT_CLASS.get(str(c).strip("*"))
    return "<td%s>%s</td>" % (' class="%s"' % cls if cls else "", _inline_html(str(c)))


def to_html(bl, fig_dir_rel):
    out = ["<!DOCTYPE html>", "<html><head><meta charset=\"utf-8\"><title>arches reproduction report</title>",
           "<style>body{font-family:sans-serif;max-width:1300px;margin:auto;padding:1em}"
           "table{border-collapse:collapse;font-size:88%}td,th{border:1px solid #bbb;padding:3px 6px;"
           "vertical-align:top}th{background:#eee}td.no{background:#fdd}td.yes{background:#dfd}"
           "td.open{background:#ffd}img{max-width:100%}figure{margin:1.5em 0}</style></head><body>"]
    for kind, x in bl:
        if kind == "h1":
            out.append("<h1>%s</h1>" % _inline_html(x))
        elif kind == "h2":
            out.append("<h2>%s</h2>" % _inline_html(x))
        elif kind == "h3":
            out.append("<h3>%s</h3>" % _inline_html(x))
        elif kind == "p":
            out.append("<p>%s</p>" % _inline_html(x))
        elif kind == "ul":
            out.append("<ul>" + "".join("<li>%s</li>" % _inline_html(i) for i in x) + "</ul>")
        elif kind == "table":
            head, rows = x
            out.append("<table><tr>" + "".join("<th>%s</th>" % html.escape(h) for h in head) + "</tr>")
            out.extend("<tr>" + "".join(_html_cell(c) for c in r) + "</tr>" for r in rows)
            out.append("</table>")
        elif kind == "figure":
            name, png, caption, others = x
            links = " ".join('<a href="%s">%s</a>' % (html.escape(os.path.join(fig_dir_rel, o)),
                                                     o.rsplit(".", 1)[-1].upper()) for o in others)
            img = '<img src="%s" alt="%s">' % (html.escape(os.path.join(fig_dir_rel, png)), name) if png else ""
            out.append("<figure>%s<figcaption>%s %s</figcaption></figure>" % (img, _inline_html(caption), links))
    out.append("</body></html>")
    return "\n".join(out) + "\n"
