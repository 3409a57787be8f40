"""Reading one run directory: analysis.json and the figure CSVs.

Every reader degrades gracefully: a missing file or column gives None / empty
arrays, and `RunData.missing` lists what was not found so the report can say
"not available" instead of failing."""
import csv
import json
import math
import os

import numpy as np

# Box widths of the paper's two systems [d]; used when a snapshot does not store L.
PAPER_BOX_WIDTH = {512: 12.39, 2048: 24.78}
# The paper's Gamma_min (Fig. 3 caption) [-].
PAPER_GAMMA_MIN = {512: 4.93, 2048: 6.59}


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return text


class Table:
    """A CSV file as columns. Numeric columns are numpy float arrays."""

    def __init__(self, rows, header):
        self.header = header
        self.columns = {}
        for k, name in enumerate(header):
            values = [_number(r[k]) if k < len(r) else math.nan for r in rows]
            if all(isinstance(v, float) for v in values):
                self.columns[name] = np.array(values, dtype=float)
            else:
                self.columns[name] = np.array([str(v) for v in values], dtype=object)
        self.rows = len(rows)

    def has(self, *names):
        return all(n in self.columns for n in names)

    def __getitem__(self, name):
        return self.columns[name]

    def where(self, mask):
        """A Table of the rows where mask is true."""
        t = Table([], self.header)
        t.columns = {k: v[mask] for k, v in self.columns.items()}
        t.rows = int(np.count_nonzero(mask))
        return t

    def at_gamma(self, gamma):
        if "gamma" not in self.columns or self.rows == 0:
            return self.where(np.zeros(self.rows, dtype=bool))
        return self.where(np.isclose(self.columns["gamma"], gamma, rtol=1e-9, atol=1e-12))


def read_table(path):
    """A Table, or None if the file does not exist or is empty."""
    if not os.path.isfile(path):
        return None
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            return None
        rows = [r for r in reader if r]
    return Table(rows, [h.strip() for h in header])


def value(d, *keys, default=None):
    """d[k0][k1]... with None for a missing key or a JSON null."""
    for k in keys:
        if not isinstance(d, dict) or k not in d or d[k] is None:
            return default
        d = d[k]
    return d


def mean_sem(point, name):
    """(mean, sem) of a point quantity stored either as {mean, sem} or as
    name_mean / name_sem; NaN where missing."""
    v = point.get(name)
    if isinstance(v, dict):
        return _f(v.get("mean")), _f(v.get("sem"))
    return _f(point.get(name + "_mean", v)), _f(point.get(name + "_sem"))


def _f(x):
    try:
        return float(x) if x is not None else math.nan
    except (TypeError, ValueError):
        return math.nan


FIGURE_CSVS = ("fig1_snapshot_grains.csv", "fig1_snapshot_arches.csv", "fig2_phi_arches.csv",
               "fig2c_arch_sizes.csv", "fig3a_fn_vs_depth.csv", "fig3b_fn_pdf.csv", "fig4_msc_forces.csv",
               "fig5_force_pdfs.csv", "fig6_stress_means.csv", "fig7_stress_pdfs.csv", "tail_fits.csv",
               "tap_series.csv", "wall_loads.csv", "bounds.csv")


class RunData:
    """One analysed run: N, the Gamma points and every figure table."""

    def __init__(self, directory):
        self.directory = directory
        self.missing = []
        path = os.path.join(directory, "analysis.json")
        self.analysis = {}
        if os.path.isfile(path):
            with open(path) as f:
                self.analysis = json.load(f)
        else:
            self.missing.append("analysis.json")
        self.points = sorted(self.analysis.get("points", []), key=lambda p: p.get("gamma", 0.0))
        self.tables = {}
        for name in FIGURE_CSVS:
            t = read_table(os.path.join(directory, name))
            if t is None:
                self.missing.append(name)
            self.tables[name.rsplit(".", 1)[0]] = t
        self.grains = self._grains()
        self.metadata = self._metadata()

    def _grains(self):
        for p in self.points:
            if p.get("grains"):
                return int(p["grains"])
        t = self.tables.get("fig1_snapshot_grains")
        if t is not None and t.has("gamma"):
            g = t["gamma"]
            return int(np.count_nonzero(g == g[0])) if t.rows else 0
        return 0

    def _metadata(self):
        """Whatever the run wrote about itself (scenario, wall time), if anything."""
        for name in ("summary.json", "run.json", "manifest.json"):
            path = os.path.join(self.directory, name)
            if os.path.isfile(path):
                try:
                    with open(path) as f:
                        return {"file": name, **json.load(f)}
                except (OSError, ValueError):
                    pass
        return {}

    @property
    def label(self):
        return "N = %d" % self.grains if self.grains else os.path.basename(os.path.normpath(self.directory))

    def table(self, name):
        return self.tables.get(name)

    def gammas(self):
        return np.array([p["gamma"] for p in self.points], dtype=float)

    def series(self, name):
        """(gamma, mean, sem) arrays of a per-point quantity."""
        g, m, s = [], [], []
        for p in self.points:
            mean, sem = mean_sem(p, name)
            g.append(p["gamma"])
            m.append(mean)
            s.append(sem)
        return np.array(g, float), np.array(m, float), np.array(s, float)

    def gamma_min(self):
        """(value, uncertainty, method) of the minimum of phi(Gamma), NaN if absent."""
        gm = self.analysis.get("gamma_min") or {}
        return _f(gm.get("value")), _f(gm.get("uncertainty")), gm.get("method", "not available")

    def point_near(self, gamma):
        """The analysed point closest to `gamma` (None if there are none)."""
        if not self.points or gamma is None or not math.isfinite(gamma):
            return None
        return min(self.points, key=lambda p: abs(p["gamma"] - gamma))

    def has_interior_minimum(self):
        """True if the analysis located Gamma_min with its parabola, i.e. inside the
        Gamma range (gamma_min.method; "grid" means the lowest phi is at an end or the
        parabola opens downwards). Read, not recomputed from the phi means."""
        return (self.analysis.get("gamma_min") or {}).get("method") == "parabola_ln_gamma"

    def point_at_gamma_min(self):
        """The point the paper's "at Gamma_min" statements are read at: the point
        nearest this run's Gamma_min if phi has an interior minimum; otherwise the
        point nearest the paper's Gamma_min for this N (4.93 for 512, 6.59 for
        2048), so those comparisons stay meaningful; see reference_note()."""
        if not self.has_interior_minimum() and self.grains in PAPER_GAMMA_MIN:
            return self.point_near(PAPER_GAMMA_MIN[self.grains])
        gm = self.analysis.get("gamma_min") or {}
        k = gm.get("nearest_point")
        raw = self.analysis.get("points", [])
        if isinstance(k, int) and 0 <= k < len(raw):
            return raw[k]
        return self.point_near(self.gamma_min()[0])

    def reference_note(self):
        """Why point_at_gamma_min() is the point it is (for the report)."""
        p = self.point_at_gamma_min()
        if p is None:
            return ""
        if not self.has_interior_minimum() and self.grains in PAPER_GAMMA_MIN:
            return ("φ(Γ) of this run has no interior minimum, so the statements “at Γ_min” are read at "
                    "Γ = %.2f, the point nearest the paper's Γ_min = %.2f for N = %d."
                    % (p["gamma"], PAPER_GAMMA_MIN[self.grains], self.grains))
        return "The statements “at Γ_min” are read at Γ = %.2f, the point nearest this run's Γ_min." % p["gamma"]

    def parameter(self, *keys, default=None):
        """analysis.json "parameters" (the analysis settings), e.g. ("tail", "threshold")."""
        return value(self.analysis, "parameters", *keys, default=default)

    def slab(self):
        """(depth, width, recorded) of the analysis slab [d] from analysis.json's
        parameters; the paper's 35 and 10 d (the analysis default) if absent."""
        d, w = self.parameter("slab_depth"), self.parameter("slab_width")
        if d is not None and w is not None:
            return float(d), float(w), True
        return 35.0, 10.0, False

    def replicas(self):
        """M per point, in Gamma order (1 where analysis.json does not say)."""
        return [int(p.get("replicas") or 1) for p in self.points]

    def steady_points(self):
        return [p for p in self.points if value(p, "convergence", "steady") is True]

    def representative_gammas(self):
        """The paper's three tap intensities of Figs. 1 and 3: the lowest Gamma, the
        point nearest Gamma_min and the highest Gamma (all points if <= 3)."""
        g = sorted(self.gammas().tolist())
        if len(g) <= 3:
            return g
        near = self.point_at_gamma_min()
        mid = near["gamma"] if near else g[len(g) // 2]
        if mid in (g[0], g[-1]):
            mid = g[len(g) // 2]
        return [g[0], mid, g[-1]]

    def box_width(self):
        for p in self.points:
            w = value(p, "snapshot", "box_width") or p.get("box_width")
            if w:
                return float(w)
        if self.grains in PAPER_BOX_WIDTH:
            return PAPER_BOX_WIDTH[self.grains]
        t = self.table("fig1_snapshot_grains")
        if t is not None and t.rows:
            return float(np.nanmax(t["x"]) + 0.5)
        return math.nan


def slab_text(runs):
    """'slab 35 ± 5 d deep' for figure titles, from the first run."""
    depth, width, recorded = runs[0].slab() if runs else (35.0, 10.0, False)
    return "slab %g ± %g d deep%s" % (depth, width / 2, "" if recorded else " (default)")
