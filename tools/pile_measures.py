#!/usr/bin/python3
"""Measurements of a static pile in arches' definitions, for arches frames and LAMMPS dumps alike.

Used by tools/cross_validate.py (docs/fidelity.md). Python 3 + numpy (Debian python3-numpy).

A pile is a `Pile`: grain positions in arches' frame (x horizontal, z vertical = LAMMPS y, grain k
= LAMMPS atom id k + 1), the box (width L, floor height box_z), the grain-grain contacts with their
normal force and the force on i, and each wall's force on each grain. Two readers build one:
  arches_piles(configurations.bin)         every recorded frame (via tools/read_arches.py)
  lammps_pile(tap_T.dump, tap_T.pairs, L)  one tap written by bench/lammps/xval_tap.in
and `measure(pile)` computes, with the definitions of the C++ code they mirror:
  phi            src/model/include/arches/packing_fraction.h: slab of 50% of the column height (floor to
                 the top of the highest grain) centred on the centre of mass, clipped to the floor,
                 full width, disk areas clipped exactly; summed in grain order as the C++ does
  contacts, wall_contacts, coordination = (2 C_gg + C_w)/N      (taps.csv; overlap xi > 0)
  wall loads     src/model/include/arches/wall_loads.h: floor_normal, floor_shear, {left,right}_wall_normal
                 and _shear [mg], normal compressive positive, a side wall's shear along +z
  F_n(depth)     src/analysis/point_analysis.cpp: grain-grain contacts, depth = free-surface
                 height (arches/pile_depth.h, columns of ~1 d) - contact point z, bins of 1 d
  Janssen K      (left + right normal)/2 / (rho g H^2 / 2), rho g = phi 4/pi, H = surface height

`python3 tools/pile_measures.py check RUN_DIR [START.data]` compares these against what arches
wrote for a run (taps.csv, fig3a_fn_vs_depth.csv) and prints the largest differences.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import read_arches  # noqa: E402

FLOOR, LEFT, RIGHT = -1, -2, -3
DEPTH_BANDS = ((0.0, 10.0), (10.0, 20.0), (20.0, 30.0), (30.0, 1.0e9))


class Pile:
    """A static configuration: see the module docstring. Arrays are numpy, grain index order."""

    def __init__(self, x, z, L, box_z=0.0, d=1.0):
        self.x = np.asarray(x, dtype=float)
        self.z = np.asarray(z, dtype=float)
        self.L, self.box_z, self.d = float(L), float(box_z), float(d)
        self.n = len(self.x)
        # grain-grain contacts: i < j, F_n (> 0 repulsive), force on i (fx, fz), contact point z
        self.gi = self.gj = np.zeros(0, dtype=int)
        self.gfn = self.gfx = self.gfz = self.gpz = np.zeros(0)
        # walls' force on each grain, per wall: arrays (n, 2) of (fx, fz); None if unknown
        self.wall_force = {FLOOR: None, LEFT: None, RIGHT: None}
        self.tap = None


# ---------------------------------------------------------------------------------- readers

def arches_piles(path):
    """Yields a Pile per frame of an arches configurations.bin, with the stored contact forces."""
    for fr in read_arches.read_configurations(path):
        g, c = fr["grains"], fr["contacts"]
        p = Pile(g["x"], g["z"], fr["box_width"], fr["box_z"], fr["grain_diameter"])
        p.tap = fr["tap"]
        nx, nz, fn, ft = c["nx"], c["nz"], c["fn"], c["ft"]
        # force on i: -F_n n + F_t t, t = (-n_z, n_x)   (src/model/include/arches/configuration.h)
        fx, fz = -fn * nx - ft * nz, -fn * nz + ft * nx
        gg = c["j"] >= 0
        p.gi, p.gj = c["i"][gg].astype(int), c["j"][gg].astype(int)
        p.gfn, p.gfx, p.gfz, p.gpz = fn[gg], fx[gg], fz[gg], c["pz"][gg]
        for wall in (FLOOR, LEFT, RIGHT):
            w = np.zeros((p.n, 2))
            sel = c["j"] == wall
            # the wall's force on the grain is the force on i of the contact
            np.add.at(w, (c["i"][sel], 0), fx[sel])
            np.add.at(w, (c["i"][sel], 1), fz[sel])
            p.wall_force[wall] = w
        yield p


def read_lammps_dump(path):
    """One frame of a LAMMPS text dump: (timestep, box bounds, dict column -> numpy array)."""
    with open(path) as f:
        lines = f.read().splitlines()
    k = lines.index("ITEM: TIMESTEP")
    step = int(lines[k + 1])
    k = next(i for i, s in enumerate(lines) if s.startswith("ITEM: NUMBER OF"))
    count = int(lines[k + 1])
    k = next(i for i, s in enumerate(lines) if s.startswith("ITEM: BOX BOUNDS"))
    bounds = [tuple(float(v) for v in lines[k + 1 + a].split()[:2]) for a in range(3)]
    k = next(i for i, s in enumerate(lines) if s.startswith("ITEM: ATOMS") or s.startswith("ITEM: ENTRIES"))
    names = lines[k].split()[2:]
    rows = lines[k + 1:k + 1 + count]
    data = np.array([[float(v) for v in r.split()] for r in rows]).reshape(count, len(names))
    return step, bounds, {name: data[:, m] for m, name in enumerate(names)}


def read_lammps_data(path):
    """Atoms of a LAMMPS data file (atom_style sphere): dict id -> (x, y), sorted by id."""
    atoms, section = {}, None
    with open(path) as f:
        for line in f:
            s = line.split("#")[0].strip()
            if not s:
                continue
            if s[0].isalpha():
                section = s.split()[0]
                continue
            if section == "Atoms":
                v = s.split()
                atoms[int(v[0])] = (float(v[4]), float(v[5]))
    ids = sorted(atoms)
    return np.array([atoms[i][0] for i in ids]), np.array([atoms[i][1] for i in ids])


def lammps_pile(dump_path, pairs_path, L, floor_y=0.0):
    """A Pile from bench/lammps/xval_tap.in's tap_T.dump (sorted by id) and tap_T.pairs."""
    _, _, a = read_lammps_dump(dump_path)
    ids = a["id"].astype(int)
    if not np.array_equal(ids, np.arange(1, len(ids) + 1)):
        raise ValueError(f"{dump_path}: atom ids are not 1..N in order (dump_modify sort id)")
    p = Pile(a["x"], a["y"], L, floor_y)
    for wall, name in ((FLOOR, "wfl"), (LEFT, "wlw"), (RIGHT, "wrw")):
        p.wall_force[wall] = np.column_stack([a[f"f_{name}[2]"], a[f"f_{name}[3]"]])
    p.lammps_total_force = np.column_stack([a["fx"], a["fy"]])
    _, _, q = read_lammps_dump(pairs_path)
    if len(q) and len(q["c_pp[1]"]):
        i, j = q["c_pp[1]"].astype(int) - 1, q["c_pp[2]"].astype(int) - 1
        dist, force, ftx, fty = q["c_pl[1]"], q["c_pl[2]"], q["c_pl[3]"], q["c_pl[4]"]
        keep = dist < p.d  # touching (compute pair/local ... cutoff radius already keeps only these)
        i, j, dist, force, ftx, fty = (v[keep] for v in (i, j, dist, force, ftx, fty))
        # compute pair/local: force = F_n (k_n xi - damping), (fx, fy) = (x_i - x_j) F_n / r on i;
        # p1, p2 = the tangential force on i (svector of gran/hooke/history's single())
        ux, uz = (p.x[i] - p.x[j]) / dist, (p.z[i] - p.z[j]) / dist
        swap = i > j
        i2, j2 = np.where(swap, j, i), np.where(swap, i, j)
        sgn = np.where(swap, -1.0, 1.0)  # the force on the lower index
        p.gi, p.gj, p.gfn = i2, j2, force
        p.gfx, p.gfz = sgn * (force * ux + ftx), sgn * (force * uz + fty)
        p.gpz = 0.5 * (p.z[i] + p.z[j])  # middle of the overlap
    return p


# ------------------------------------------------------------------------------- measures

def _area_below(h, r):
    if h <= -r:
        return 0.0
    if h >= r:
        return math.pi * r * r
    return r * r * (math.pi - math.acos(h / r)) + h * math.sqrt(r * r - h * h)


def disk_area_in_band(zc, r, lo, hi):
    if not hi > lo:
        return 0.0
    return _area_below(hi - zc, r) - _area_below(lo - zc, r)


def packing_fraction(p, slab_fraction=0.5):
    """src/model/packing_fraction.cpp, operation for operation (same sums in the same order)."""
    r = 0.5 * p.d
    top, sum_z = p.box_z, 0.0
    for z in p.z.tolist():
        top = max(top, z + r)
        sum_z += z
    zcm = sum_z / float(p.n)
    height = top - p.box_z
    half = 0.5 * slab_fraction * height
    lo, hi = max(p.box_z, zcm - half), zcm + half
    area = (hi - lo) * p.L
    covered = 0.0
    for z in p.z.tolist():
        covered += disk_area_in_band(z, r, lo, hi)
    return {"phi": covered / area, "slab_bottom": lo, "slab_top": hi, "column_height": height, "zcm": zcm}


def free_surface_height(p, column_width=1.0):
    """src/model/pile_depth.cpp."""
    columns = max(1, int(math.floor(p.L / column_width)))
    width = p.L / columns
    r = 0.5 * p.d
    top = [-1.0e300] * columns
    for x, z in zip(p.x.tolist(), p.z.tolist()):
        k = min(max(int(math.floor(x / width)), 0), columns - 1)
        top[k] = max(top[k], z + r)
    used = [t for t in top if t > -1.0e299]
    return sum(used) / len(used)


def geometric_contacts(p):
    """Touching pairs from positions (overlap > 0): (i, j) arrays with i < j, and per-wall masks."""
    dx = p.x[:, None] - p.x[None, :]
    dz = p.z[:, None] - p.z[None, :]
    i, j = np.nonzero(np.triu((dx * dx + dz * dz) < p.d * p.d, k=1))
    r = 0.5 * p.d
    walls = {FLOOR: (p.z - p.box_z) < r, LEFT: p.x < r, RIGHT: (p.L - p.x) < r}
    return i, j, walls


def wall_loads(p):
    """The grains' loads on the walls (arches/wall_loads.h) from the walls' forces on the grains."""
    out = {}
    f = p.wall_force
    out["floor_normal"] = float(f[FLOOR][:, 1].sum())       # wall pushes grains up by F_n
    out["floor_shear"] = float(-f[FLOOR][:, 0].sum())       # grains' force on the floor, +x
    out["left_wall_normal"] = float(f[LEFT][:, 0].sum())    # left wall pushes grains to +x
    out["left_wall_shear"] = float(-f[LEFT][:, 1].sum())    # grains' force on the wall, +z
    out["right_wall_normal"] = float(-f[RIGHT][:, 0].sum())
    out["right_wall_shear"] = float(-f[RIGHT][:, 1].sum())
    return out


def grain_balance(p):
    """Net force on each grain from the contacts listed in p plus gravity (0, -1) mg: the
    grain-grain forces (+ on i, - on j) and the walls'. A static pile has |net| < the settling
    threshold on every load-bearing grain; a larger value means a force is missing or misread."""
    net = np.zeros((p.n, 2))
    np.add.at(net, (p.gi, 0), p.gfx)
    np.add.at(net, (p.gi, 1), p.gfz)
    np.add.at(net, (p.gj, 0), -p.gfx)
    np.add.at(net, (p.gj, 1), -p.gfz)
    for w in p.wall_force.values():
        net += w
    net[:, 1] -= 1.0
    return net


def fn_depth(p, bin_width=1.0, column_width=1.0):
    """Grain-grain (depth bin -> (sum F_n, count)) as point_analysis.cpp bins them."""
    surface = free_surface_height(p, column_width)
    depth = surface - p.gpz
    b = np.where(depth <= 0.0, 0, np.floor(depth / bin_width)).astype(int)
    nb = int(b.max()) + 1 if len(b) else 0
    return np.bincount(b, weights=p.gfn, minlength=nb), np.bincount(b, minlength=nb), surface


def measure(p):
    """Every compared quantity of one static pile, as a flat dict."""
    m = {}
    pf = packing_fraction(p)
    m["phi"] = pf["phi"]
    m["column_height"] = pf["column_height"]
    i, j, walls = geometric_contacts(p)
    cw = int(sum(int(w.sum()) for w in walls.values()))
    m["contacts"] = len(i) + cw
    m["wall_contacts"] = cw
    m["coordination"] = (2.0 * len(i) + cw) / p.n
    m.update(wall_loads(p))
    m["support_z"] = m["floor_normal"] - m["left_wall_shear"] - m["right_wall_shear"]
    m["side_friction_up"] = -(m["left_wall_shear"] + m["right_wall_shear"])  # walls hold grains up by
    net = grain_balance(p)
    ncount = np.bincount(i, minlength=p.n) + np.bincount(j, minlength=p.n) + sum(w.astype(int) for w in walls.values())
    lb = ncount >= 2
    m["max_net_force"] = float(np.hypot(net[lb, 0], net[lb, 1]).max()) if lb.any() else 0.0
    s, c, surface = fn_depth(p)
    m["surface"] = surface
    m["fn_mean"] = float(p.gfn.mean()) if len(p.gfn) else float("nan")
    depth = surface - p.gpz
    for lo, hi in DEPTH_BANDS:
        sel = (depth >= lo) & (depth < hi)
        key = f"fn_d{int(lo)}_{int(hi)}" if hi < 1e8 else f"fn_d{int(lo)}_"
        m[key] = float(p.gfn[sel].mean()) if sel.any() else float("nan")
    rho_g = m["phi"] * 4.0 / math.pi
    m["janssen_K"] = 0.5 * (m["left_wall_normal"] + m["right_wall_normal"]) / (0.5 * rho_g * surface ** 2)
    m["_depth_sum"], m["_depth_count"] = s, c
    return m


# --------------------------------------------------------------------------------- checks

def check_run(run_dir, start_data=None):
    """Python measures of every recorded frame of an arches run against the run's own outputs."""
    pdir = os.path.join(run_dir, "point_000", "replica_000")
    taps = read_arches.read_taps(os.path.join(pdir, "taps.csv"))
    row = {int(t["tap"]): t for t in taps}
    worst = {}

    def note(key, value):
        worst[key] = max(worst.get(key, 0.0), abs(value))

    total_s, total_c = np.zeros(0), np.zeros(0)
    frames = 0
    for p in arches_piles(os.path.join(pdir, "configurations.bin")):
        frames += 1
        t = row[p.tap]
        m = measure(p)
        note("phi", m["phi"] - t["phi"])
        note("contacts", m["contacts"] - t["contacts"])
        note("wall_contacts", m["wall_contacts"] - t["wall_contacts"])
        note("coordination", m["coordination"] - t["mean_coordination"])
        for k in ("floor_normal", "floor_shear", "left_wall_normal", "left_wall_shear",
                  "right_wall_normal", "right_wall_shear"):
            note(k, m[k] - t[k])
        note("support_z - N (mg)", m["support_z"] - p.n)
        note("max net force, grains (mg)", m["max_net_force"])
        s, c = m["_depth_sum"], m["_depth_count"]
        nb = max(len(s), len(total_s))
        total_s = np.pad(total_s, (0, nb - len(total_s))) + np.pad(s, (0, nb - len(s)))
        total_c = np.pad(total_c, (0, nb - len(total_c))) + np.pad(c, (0, nb - len(c)))
    fig = np.genfromtxt(os.path.join(run_dir, "fig3a_fn_vs_depth.csv"), delimiter=",", names=True)
    fig = np.atleast_1d(fig)
    for r in fig:
        b = int(round(r["depth"] - 0.5))
        if b < len(total_c) and total_c[b] > 0:
            note("fig3a fn_mean (relative)", (total_s[b] / total_c[b]) / r["fn_mean"] - 1.0)
            note("fig3a contacts", total_c[b] - r["contacts"])
    result = {"frames": frames, "worst": worst}
    if start_data:
        x, y = read_lammps_data(start_data)
        p = Pile(x, y, next(arches_piles(os.path.join(pdir, "configurations.bin"))).L)
        result["start_phi"] = packing_fraction(p)["phi"]
    return result


def main(argv):
    if len(argv) >= 2 and argv[0] == "check":
        res = check_run(argv[1], argv[2] if len(argv) > 2 else None)
        print(f"{argv[1]}: {res['frames']} frames; largest |python - arches|:")
        for k, v in res["worst"].items():
            print(f"  {k:32s} {v:.3g}")
        if "start_phi" in res:
            print(f"  phi of {argv[2]}: {res['start_phi']!r}")
        return 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
