#!/usr/bin/python3
"""Cross-validation of arches against LAMMPS from the same start, tap by tap (docs/fidelity.md).

    tools/cross_validate.py run --out DIR --gamma 4.93 --taps 20 [--start START.data]
        1. the start: START.data, or a fresh arches deposition (--seed, default 11) plus one tap at
           --start-gamma (4.93), exported with `arches export` to DIR/start.data
        2. arches: a scenario with /deposition/start = "file" (tap 0 = its settle), one Gamma,
           0 discarded + K recorded taps (DIR/arches/), `--set KEY=VALUE` passed on
        3. LAMMPS: bench/lammps/xval_tap.in from the same file (DIR/lammps/), `--lammps-var
           NAME=VALUE` passed on as -var
        4. the measures of every tap, with one code (tools/pile_measures.py) for both:
           DIR/measures_arches.csv, DIR/measures_lammps.csv, DIR/fn_depth.csv
        5. the comparison: DIR/compare.csv (tap by tap) and DIR/compare.md (tables, checks)
       Finished steps are reused (rerun with an empty DIR to start over).
    tools/cross_validate.py compare A.csv B.csv --labels NAME_A,NAME_B --out PREFIX
        the same comparison of any two measure tables (e.g. arches against arches with a tiny
        perturbation: the chaotic spread of two chains from the same start)
    tools/cross_validate.py loads NAME=arches:RUN_DIR NAME=lammps:LAMMPS_DIR ... --out PREFIX
        wall loads chain by chain (every point and replica of an arches run, or one LAMMPS chain):
        Janssen K, side and floor loads, how often the side-wall friction points down, and how the
        side-wall load is shared over heights (docs/model.md, "Wall loads and locked-in stress")

Every simulation runs under `nice -n 10`, one at a time. Python 3 + numpy (Debian python3-numpy).
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import pile_measures as pm  # noqa: E402
import read_arches  # noqa: E402

DT = 1.0e-4
WALLS = ("floor_normal", "floor_shear", "left_wall_normal", "left_wall_shear",
         "right_wall_normal", "right_wall_shear")
# (column, label, unit, digits) in the order of the tables
QUANTITIES = [
    ("phi", "phi (slab)", "-", 4),
    ("coordination", "Z = (2 C_gg + C_w)/N", "-", 3),
    ("contacts", "contacts", "-", 1),
    ("wall_contacts", "wall contacts", "-", 1),
    ("floor_normal", "floor normal", "mg", 1),
    ("side_friction_up", "side-wall friction holding grains up = floor - N m g", "mg", 1),
    ("left_wall_normal", "left wall normal", "mg", 1),
    ("right_wall_normal", "right wall normal", "mg", 1),
    ("left_wall_shear", "left wall shear (+z on wall)", "mg", 1),
    ("right_wall_shear", "right wall shear (+z on wall)", "mg", 1),
    ("floor_shear", "floor shear (+x on floor)", "mg", 1),
    ("janssen_K", "Janssen K = mean side normal / (phi 4/pi H^2/2)", "-", 3),
    ("fn_mean", "<F_n> grain-grain", "mg", 2),
    ("fn_d0_10", "<F_n> depth 0-10 d", "mg", 2),
    ("fn_d10_20", "<F_n> depth 10-20 d", "mg", 2),
    ("fn_d20_30", "<F_n> depth 20-30 d", "mg", 2),
    ("fn_d30_", "<F_n> depth > 30 d", "mg", 2),
    ("column_height", "column height", "d", 3),
    ("settle_time", "settle time (pulse included)", "sqrt(d/g)", 2),
    ("max_net_force", "max net force, load-bearing grains", "mg", 6),
]
COLUMNS = ["tap", "capped"] + [q[0] for q in QUANTITIES]


def log(msg):
    print(f"cross_validate: {msg}", file=sys.stderr, flush=True)


def run_niced(cmd, cwd=None):
    log(" ".join(cmd))
    subprocess.run(["nice", "-n", "10"] + cmd, cwd=cwd, check=True)


def data_header(path):
    """N and L from a LAMMPS data file (L from arches' title line, else the x bounds' walls)."""
    n, L = None, None
    with open(path) as f:
        for line in f:
            m = re.search(r"\bL=([0-9.eE+-]+)", line)
            if m and L is None and line.startswith("#"):
                L = float(m.group(1))
            m = re.match(r"\s*(\d+)\s+atoms\b", line)
            if m:
                n = int(m.group(1))
            if line.startswith("Atoms"):
                break
    return n, L


# -------------------------------------------------------------------------------- steps

def make_start(args, out):
    """A fresh arches deposition plus one tap, exported: DIR/start.data."""
    data = os.path.join(out, "start.data")
    if os.path.exists(data):
        return data
    sdir = os.path.join(out, "start")
    os.makedirs(sdir, exist_ok=True)
    scen = {"name": "xval-start", "system": {"grains": args.grains, "box_width": args.box_width},
            "deposition": {"seed": args.seed},
            "protocol": {"gamma": [args.start_gamma], "taps_discard": 0, "taps_record": 1},
            "output": {"configurations": True}}
    with open(os.path.join(sdir, "scenario.json"), "w") as f:
        json.dump(scen, f, indent=1)
    run_dir = os.path.join(sdir, "run")
    if os.path.exists(run_dir):
        shutil.rmtree(run_dir)
    run_niced([args.arches, "run", os.path.join(sdir, "scenario.json"), "--out", run_dir, "--no-analysis"])
    run_niced([args.arches, "export", os.path.join(run_dir, "point_000", "replica_000", "configurations.bin"),
               "--tap", "1", "--lammps-data", data])
    return data


def run_arches(args, out, data, n, L):
    adir = os.path.join(out, "arches")
    run_dir = os.path.join(adir, "run")
    summary = os.path.join(run_dir, "summary.json")
    if os.path.exists(summary) and json.load(open(summary)).get("status") == "complete":
        return run_dir
    os.makedirs(adir, exist_ok=True)
    scen = {"name": "xval", "system": {"grains": n, "box_width": L},
            "deposition": {"start": "file", "file": os.path.abspath(data)},
            "protocol": {"gamma": [args.gamma], "taps_discard": 0, "taps_record": args.taps},
            "output": {"configurations": True}}
    path = os.path.join(adir, "scenario.json")
    with open(path, "w") as f:
        json.dump(scen, f, indent=1)
    if os.path.exists(run_dir):
        shutil.rmtree(run_dir)
    cmd = [args.arches, "run", path, "--out", run_dir]
    for s in args.set:
        cmd += ["--set", s]
    run_niced(cmd)
    return run_dir


def run_lammps(args, out, data, L):
    ldir = os.path.join(out, "lammps")
    logf = os.path.join(ldir, "log.lammps")
    if os.path.exists(logf) and "XVAL_DONE" in open(logf).read():
        return ldir
    os.makedirs(ldir, exist_ok=True)
    # run copies: the input re-reads itself (jump SELF), so an edit of the repository's file
    # during a run must not reach it
    for name in ("xval_tap.in", "model.in"):
        shutil.copyfile(os.path.join(REPO, "bench", "lammps", name), os.path.join(ldir, name))
    cmd = [args.lmp, "-in", os.path.join(ldir, "xval_tap.in"), "-var", "data", os.path.abspath(data),
           "-var", "model", os.path.join(ldir, "model.in"),
           "-var", "L", repr(L), "-var", "Gamma", repr(args.gamma), "-var", "ntaps", str(args.taps),
           "-var", "out", os.path.abspath(ldir), "-log", logf, "-screen", "none"]
    for v in args.lammps_var:
        name, _, value = v.partition("=")
        cmd += ["-var", name, value]
    run_niced(cmd)
    return ldir


# ----------------------------------------------------------------------------- measures

def arches_measures(run_dir):
    """Rows per tap: tap 0 from taps.csv (its frame is not recorded), taps 1.. from the frames."""
    pdir = os.path.join(run_dir, "point_000", "replica_000")
    taps = read_arches.read_taps(os.path.join(pdir, "taps.csv"))
    csvrow = {int(t["tap"]): t for t in np.atleast_1d(taps)}
    rows, depth, checks = [], {}, {}

    def worst(key, v):
        checks[key] = max(checks.get(key, 0.0), abs(float(v)))

    t0 = csvrow[0]
    r = {k: float("nan") for k in COLUMNS}
    r.update(tap=0, capped=int(t0["capped"]), phi=t0["phi"], coordination=t0["mean_coordination"],
             contacts=t0["contacts"], wall_contacts=t0["wall_contacts"], column_height=t0["column_height"],
             settle_time=t0["settle_time"], max_net_force=t0["max_net_force"])
    for k in WALLS:
        r[k] = t0[k]
    r["side_friction_up"] = -(t0["left_wall_shear"] + t0["right_wall_shear"])
    rows.append(r)
    for p in pm.arches_piles(os.path.join(pdir, "configurations.bin")):
        m = pm.measure(p)
        t = csvrow[p.tap]
        # the Python measures against arches' own (definitions agree: docs/fidelity.md)
        worst("phi: python - taps.csv", m["phi"] - t["phi"])
        worst("coordination: python - taps.csv", m["coordination"] - t["mean_coordination"])
        worst("contacts: python - taps.csv", m["contacts"] - t["contacts"])
        for k in WALLS:
            worst("wall loads: python - taps.csv [mg]", m[k] - t[k])
        r = {k: m.get(k, float("nan")) for k in COLUMNS}
        r.update(tap=p.tap, capped=int(t["capped"]), settle_time=t["settle_time"])
        rows.append(r)
        depth[p.tap] = (m["_depth_sum"], m["_depth_count"])
    return rows, depth, checks


def lammps_measures(ldir, L):
    taps = {}
    with open(os.path.join(ldir, "taps.txt")) as f:
        next(f)
        for line in f:
            v = line.split()
            taps[v[0]] = (int(v[1]), int(v[2]), float(v[3]))
    rows, depth, checks = [], {}, {}
    for key, (steps, capped, floor_y) in taps.items():
        p = pm.lammps_pile(os.path.join(ldir, f"tap_{key}.dump"), os.path.join(ldir, f"tap_{key}.pairs"), L, floor_y)
        m = pm.measure(p)
        net = pm.grain_balance(p)
        checks["force balance: contacts + gravity - LAMMPS f [mg]"] = max(
            checks.get("force balance: contacts + gravity - LAMMPS f [mg]", 0.0),
            float(np.abs(net - p.lammps_total_force).max()))
        r = {k: m.get(k, float("nan")) for k in COLUMNS}
        r.update(tap=key if key == "relaxed" else int(key), capped=capped, settle_time=steps * DT)
        rows.append(r)
        depth[r["tap"]] = (m["_depth_sum"], m["_depth_count"])
    return rows, depth, checks


def start_checks(ldir, data, start_run_frame, L):
    """The start configuration as LAMMPS read it against the file and against arches' frame."""
    out = {}
    p = pm.lammps_pile(os.path.join(ldir, "tap_start.dump"), os.path.join(ldir, "tap_start.pairs"), L)
    x, y = pm.read_lammps_data(data)
    out["start: |x, z| LAMMPS dump - data file (max)"] = float(max(np.abs(p.x - x).max(), np.abs(p.z - y).max()))
    q = pm.Pile(x, y, L)
    phi_data, phi_dump = pm.packing_fraction(q)["phi"], pm.packing_fraction(p)["phi"]
    out["start: phi (python) of the data file"] = repr(phi_data)
    out["start: phi (python) of LAMMPS' dump of it, minus that of the file"] = phi_dump - phi_data
    if start_run_frame is not None:
        a = start_run_frame
        out["start: phi in arches' taps.csv of the exported tap"] = repr(a["phi_csv"])
        out["start: phi (python) of LAMMPS' dump minus arches' taps.csv"] = phi_dump - a["phi_csv"]
        ka = {(int(i), int(j)): fn for i, j, fn in zip(a["pile"].gi, a["pile"].gj, a["pile"].gfn)}
        kl = {(int(i), int(j)): fn for i, j, fn in zip(p.gi, p.gj, p.gfn)}
        out["start: grain-grain contacts arches / LAMMPS"] = f"{len(ka)} / {len(kl)}, common {len(set(ka) & set(kl))}"
        common = sorted(set(ka) & set(kl))
        d = np.array([kl[c] - ka[c] for c in common])
        out["start: F_n LAMMPS - arches, max over contacts [mg]"] = float(np.abs(d).max())
        wa, wl = pm.wall_loads(a["pile"]), pm.wall_loads(p)
        out["start: wall normal loads LAMMPS - arches, max [mg]"] = float(max(
            abs(wl[k] - wa[k]) for k in ("floor_normal", "left_wall_normal", "right_wall_normal")))
    return out


def exported_frame(data):
    """The arches frame a data file was exported from (its comment line names it), if still there."""
    with open(data) as f:
        head = f.readline() + f.readline()
    m = re.search(r"export of (\S+): point \d+, tap (\d+)", head)
    if not m:
        return None
    path, tap = m.group(1), int(m.group(2))
    if not os.path.isabs(path):
        path = os.path.join(os.path.dirname(os.path.abspath(data)), path)
    if not os.path.exists(path):
        path = os.path.join(os.path.dirname(os.path.abspath(data)), "start", "run", "point_000", "replica_000",
                            "configurations.bin")
    if not os.path.exists(path):
        return None
    for p in pm.arches_piles(path):
        if p.tap == tap:
            taps = read_arches.read_taps(os.path.join(os.path.dirname(path), "taps.csv"))
            phi = float(np.atleast_1d(taps)[np.atleast_1d(taps)["tap"] == tap]["phi"][0])
            return {"pile": p, "phi_csv": phi}
    return None


# ---------------------------------------------------------------------------- comparison

def write_rows(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([r["tap"]] + [repr(float(r[k])) if k != "capped" else int(r[k]) for k in COLUMNS[1:]])


def read_rows(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            tap = r["tap"]
            rows.append({k: (float(v) if k != "tap" else (int(v) if v.lstrip("-").isdigit() else v))
                         for k, v in r.items()})
    return rows


def fmt(v, digits):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    if digits >= 6:
        return f"{v:.2g}"
    return f"{v:.{digits}f}"


def stats(vals):
    v = np.array([x for x in vals if math.isfinite(x)])
    if len(v) == 0:
        return None
    sd = float(v.std(ddof=1)) if len(v) > 1 else float("nan")
    return {"mean": float(v.mean()), "sd": sd, "min": float(v.min()), "max": float(v.max()), "n": len(v)}


def compare(rows_a, rows_b, label_a, label_b, out_prefix, title, checks=None, notes=None,
            rows_c=None, label_c=None):
    """compare.csv (tap by tap) and compare.md (summary over taps >= 1, tap 0, tap-by-tap table).
    rows_c: a baseline chain from the same start (e.g. arches with a 5% longer window); its
    difference from rows_a (label_c - label_a) and ratio are added to the summary, as the size of
    a difference that chaos alone makes."""
    ta = {r["tap"]: r for r in rows_a if isinstance(r["tap"], int)}
    tc = {r["tap"]: r for r in rows_c if isinstance(r["tap"], int)} if rows_c else None
    tb = {r["tap"]: r for r in rows_b if isinstance(r["tap"], int)}
    common = sorted(set(ta) & set(tb))
    with open(out_prefix + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        head = ["tap"]
        for q in QUANTITIES:
            head += [f"{q[0]}_{label_a}", f"{q[0]}_{label_b}", f"{q[0]}_diff"]
        w.writerow(head)
        for t in common:
            line = [t]
            for q in QUANTITIES:
                a, b = float(ta[t][q[0]]), float(tb[t][q[0]])
                line += [repr(a), repr(b), repr(b - a)]
            w.writerow(line)
    taps = [t for t in common if t >= 1]
    md = [f"# {title}", ""]
    if notes:
        md += notes + [""]
    md += [f"Taps 1-{taps[-1] if taps else 0} ({len(taps)} taps) of each chain, both from the same start; "
           f"'spread' is the tap-to-tap standard deviation, sqrt((sd_a^2 + sd_b^2)/2); "
           f"'diff' = {label_b} - {label_a} of the means over taps; 'ratio' = |diff| / spread.", "",
           f"| quantity | unit | {label_a}: mean ± sd [min, max] | {label_b}: mean ± sd [min, max] | diff | spread | ratio |"
           + (f" baseline {label_c} - {label_a}: diff | ratio |" if tc else ""),
           "|---|---|---|---|---|---|---|" + ("---|---|" if tc else "")]
    if tc:
        md[-4] += (f" The baseline columns compare {label_a} with {label_c}, a chain of the same code from the "
                   f"same start: the difference two chains make by chance.")
    for key, label, unit, dg in QUANTITIES:
        sa, sb = stats([float(ta[t][key]) for t in taps]), stats([float(tb[t][key]) for t in taps])
        if sa is None or sb is None:
            continue
        spread = math.sqrt(0.5 * (sa["sd"] ** 2 + sb["sd"] ** 2)) if len(taps) > 1 else float("nan")
        diff = sb["mean"] - sa["mean"]
        ratio = abs(diff) / spread if spread > 0 else float("nan")
        cell = lambda s: f"{fmt(s['mean'], dg)} ± {fmt(s['sd'], dg)} [{fmt(s['min'], dg)}, {fmt(s['max'], dg)}]"
        line = (f"| {label} | {unit} | {cell(sa)} | {cell(sb)} | {fmt(diff, dg)} | {fmt(spread, dg)} | "
                f"{fmt(ratio, 1)} |")
        if tc:
            ctaps = [t for t in taps if t in tc]
            sc = stats([float(tc[t][key]) for t in ctaps])
            if sc is not None:
                sp = math.sqrt(0.5 * (sa["sd"] ** 2 + sc["sd"] ** 2))
                line += f" {fmt(sc['mean'] - sa['mean'], dg)} | {fmt(abs(sc['mean'] - sa['mean']) / sp if sp > 0 else float('nan'), 1)} |"
            else:
                line += " - | - |"
        md.append(line)
    if 0 in ta and 0 in tb:
        md += ["", f"Tap 0 (the settle of the start, no pulse): {label_a} / {label_b}", "",
               "| quantity | " + label_a + " | " + label_b + " | diff |", "|---|---|---|---|"]
        for key, label, unit, dg in QUANTITIES:
            a, b = float(ta[0][key]), float(tb[0][key])
            if math.isfinite(a) and math.isfinite(b):
                if key == "phi":
                    cells = f"{a:.8f} | {b:.8f} | {b - a:.2g}"
                else:
                    cells = f"{fmt(a, dg)} | {fmt(b, dg)} | {(f'{b - a:.2g}' if dg >= 6 else fmt(b - a, dg))}"
                md.append(f"| {label} [{unit}] | {cells} |")
    md += ["", "Tap by tap:", "",
           f"| tap | phi {label_a} | phi {label_b} | Z {label_a} | Z {label_b} | floor {label_a} | floor {label_b} | "
           f"walls L+R {label_a} | walls L+R {label_b} | side friction up {label_a} | side friction up {label_b} | "
           f"<F_n> {label_a} | <F_n> {label_b} |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for t in common:
        a, b = ta[t], tb[t]
        md.append(f"| {t} | {a['phi']:.4f} | {b['phi']:.4f} | {a['coordination']:.3f} | {b['coordination']:.3f} | "
                  f"{a['floor_normal']:.1f} | {b['floor_normal']:.1f} | "
                  f"{a['left_wall_normal'] + a['right_wall_normal']:.1f} | {b['left_wall_normal'] + b['right_wall_normal']:.1f} | "
                  f"{a['side_friction_up']:.1f} | {b['side_friction_up']:.1f} | {fmt(a['fn_mean'], 2)} | {fmt(b['fn_mean'], 2)} |")
    extra = [r for r in rows_a + rows_b if not isinstance(r["tap"], int)]
    for r in extra:
        md += ["", f"Extra row '{r['tap']}': phi {r['phi']:.4f}, Z {r['coordination']:.3f}, floor {r['floor_normal']:.1f}, "
               f"walls {r['left_wall_normal']:.1f} / {r['right_wall_normal']:.1f}, shears {r['left_wall_shear']:.1f} / "
               f"{r['right_wall_shear']:.1f} mg"]
    if checks:
        md += ["", "Checks:", ""]
        for k, v in checks.items():
            md.append(f"- {k}: {v if isinstance(v, str) else f'{v:.3g}'}")
    with open(out_prefix + ".md", "w") as f:
        f.write("\n".join(md) + "\n")
    return out_prefix + ".md"


def write_depth(path, depth_a, depth_b, label_a, label_b):
    """The <F_n>(depth) profile pooled over taps >= 1 (sum F_n / count per bin), both codes."""
    def pool(d):
        s, c = np.zeros(0), np.zeros(0)
        for t, (ds, dc) in d.items():
            if not isinstance(t, int) or t < 1:
                continue
            n = max(len(s), len(ds))
            s = np.pad(s, (0, n - len(s))) + np.pad(ds, (0, n - len(ds)))
            c = np.pad(c, (0, n - len(c))) + np.pad(dc, (0, n - len(dc)))
        return s, c
    sa, ca = pool(depth_a)
    sb, cb = pool(depth_b)
    n = max(len(ca), len(cb))
    sa, ca, sb, cb = (np.pad(v, (0, n - len(v))) for v in (sa, ca, sb, cb))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["depth", f"fn_mean_{label_a}", f"contacts_{label_a}", f"fn_mean_{label_b}", f"contacts_{label_b}"])
        for b in range(n):
            w.writerow([b + 0.5, f"{sa[b] / ca[b]:.6g}" if ca[b] else "", int(ca[b]),
                        f"{sb[b] / cb[b]:.6g}" if cb[b] else "", int(cb[b])])


# ------------------------------------------------------------------------------ wall loads

BANDS = ((0.0, 8.0), (8.0, 16.0), (16.0, 24.0), (24.0, 32.0), (32.0, 1.0e9))


def side_load_bands(p):
    """Mean side-wall normal load per wall [mg] carried by grains whose centres lie in each
    height band above the floor."""
    w = p.wall_force[pm.LEFT][:, 0] - p.wall_force[pm.RIGHT][:, 0]
    h = p.z - p.box_z
    return [0.5 * float(w[(h >= lo) & (h < hi)].sum()) for lo, hi in BANDS]


def lammps_params(ldir):
    """The parameters a LAMMPS chain ran with (params.txt; older runs: from the echoed log)."""
    path = os.path.join(ldir, "params.txt")
    if os.path.exists(path):
        v = open(path).read().split()
        return {k: (float(x) if re.match(r"^-?[0-9.]+(e[-+]?[0-9]+)?$", x) else x) for k, x in zip(v[::2], v[1::2])}
    logf = os.path.join(ldir, "log.lammps")
    m = re.search(r"variable A\s+equal ([0-9.eE+-]+)/PI\^4", open(logf).read()) if os.path.exists(logf) else None
    return {"Gamma": float(m.group(1))} if m else {}


def chains_of(spec):
    """(label, gamma, [Pile, ...]) for each chain of NAME=arches:RUN_DIR or NAME=lammps:DIR."""
    name, _, rest = spec.partition("=")
    kind, _, path = rest.partition(":")
    if kind == "arches":
        scen = json.load(open(os.path.join(path, "scenario.resolved.json")))
        gammas = scen["protocol"]["gamma"]
        for k, g in enumerate(gammas):
            pdir = os.path.join(path, f"point_{k:03d}")
            reps = sorted(d for d in os.listdir(pdir) if d.startswith("replica_"))
            for r in reps:
                cb = os.path.join(pdir, r, "configurations.bin")
                label = name if len(gammas) == 1 and len(reps) == 1 else f"{name} G={g} r{int(r[-3:])}"
                yield label, g, list(pm.arches_piles(cb))
    elif kind == "lammps":
        piles, L = [], float(lammps_params(path).get("L", 12.39))
        with open(os.path.join(path, "taps.txt")) as f:
            next(f)
            for line in f:
                v = line.split()
                if v[0] in ("0", "relaxed"):
                    continue
                piles.append(pm.lammps_pile(os.path.join(path, f"tap_{v[0]}.dump"),
                                            os.path.join(path, f"tap_{v[0]}.pairs"), L, float(v[3])))
        yield name, lammps_params(path).get("Gamma", float("nan")), piles
    else:
        raise SystemExit(f"loads: {spec}: expected NAME=arches:RUN_DIR or NAME=lammps:DIR")


def cmd_loads(args):
    head = ("| chain | Gamma | taps | phi mean [last] | K mean ± sd [min, max] | side wall normal, mean of L, R [min, max] (mg) | "
            "floor normal mean [min, max] (mg) | taps with friction down (floor > N) | side-wall load share by height "
            "0-8/8-16/16-24/24-32/32+ d |")
    md = [head, "|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for spec in args.chains:
        for label, gamma, piles in chains_of(spec):
            if not piles:
                continue
            ms = [pm.measure(p) for p in piles]
            K = np.array([m["janssen_K"] for m in ms])
            side = np.array([0.5 * (m["left_wall_normal"] + m["right_wall_normal"]) for m in ms])
            floor = np.array([m["floor_normal"] for m in ms])
            phi = np.array([m["phi"] for m in ms])
            n = piles[0].n
            bands = np.array([side_load_bands(p) for p in piles]).mean(axis=0)
            share = "/".join(f"{b / bands.sum():.2f}" for b in bands)
            down = int((floor > n).sum())
            md.append(f"| {label} | {gamma:g} | {len(ms)} | {phi.mean():.3f} [{phi[-1]:.3f}] | "
                      f"{K.mean():.2f} ± {K.std(ddof=1) if len(K) > 1 else 0:.2f} [{K.min():.2f}, {K.max():.2f}] | "
                      f"{side.mean():.0f} [{side.min():.0f}, {side.max():.0f}] | {floor.mean():.0f} [{floor.min():.0f}, "
                      f"{floor.max():.0f}] | {down} of {len(ms)} | {share} |")
            for m, p in zip(ms, piles):
                rows.append([label, gamma, p.tap if p.tap is not None else "", m["phi"], m["janssen_K"],
                             m["left_wall_normal"], m["right_wall_normal"], m["floor_normal"], m["side_friction_up"]]
                            + side_load_bands(p))
    if len(rows) > 2:
        K = np.array([r[4] for r in rows])
        up = np.array([r[8] for r in rows])
        ph = np.array([r[3] for r in rows])
        md += ["", f"All {len(rows)} taps above pooled: Pearson r(K, side-wall friction holding grains up) = "
               f"{np.corrcoef(K, up)[0, 1]:.2f}, r(K, phi) = {np.corrcoef(K, ph)[0, 1]:.2f}."]
    hyd = [((40.0 - lo) ** 2 - (40.0 - min(hi, 40.0)) ** 2) / 1600.0 for lo, hi in BANDS]
    md += ["", "K = mean side-wall normal load / (phi 4/pi H^2 / 2), H = free-surface height; the share of a "
           "hydrostatic load (sigma_xx proportional to the depth) in a 40 d column would be "
           + "/".join(f"{h:.2f}" for h in hyd) + "."]
    with open(args.out + ".md", "w") as f:
        f.write("\n".join(md) + "\n")
    with open(args.out + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["chain", "gamma", "tap", "phi", "janssen_K", "left_wall_normal", "right_wall_normal",
                    "floor_normal", "side_friction_up"] + [f"side_load_{int(lo)}_{int(hi) if hi < 1e8 else ''}"
                                                          for lo, hi in BANDS])
        for r in rows:
            w.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in r])
    print("\n".join(md))
    return 0


# --------------------------------------------------------------------------------- main

def cmd_run(args):
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    if args.start:
        data = os.path.join(out, "start.data")
        if not os.path.exists(data):
            shutil.copyfile(args.start, data)
    else:
        data = make_start(args, out)
    n, L = data_header(data)
    L = L if L is not None else args.box_width
    checks = {}
    rows_a = rows_b = None
    if not args.no_arches:
        run_dir = run_arches(args, out, data, n, L)
        rows_a, depth_a, c = arches_measures(run_dir)
        checks.update(c)
        write_rows(os.path.join(out, "measures_arches.csv"), rows_a)
    if not args.no_lammps:
        ldir = run_lammps(args, out, data, L)
        rows_b, depth_b, c = lammps_measures(ldir, L)
        checks.update(c)
        checks.update(start_checks(ldir, data, exported_frame(data), L))
        write_rows(os.path.join(out, "measures_lammps.csv"), rows_b)
    if rows_a is not None and rows_b is not None:
        write_depth(os.path.join(out, "fn_depth.csv"), depth_a, depth_b, "arches", "lammps")
        notes = [f"Gamma = {args.gamma}, N = {n}, L = {L}, start {os.path.basename(data)}; "
                 f"arches --set: {' '.join(args.set) or 'none'}; LAMMPS -var: {' '.join(args.lammps_var) or 'none'}."]
        md = compare(rows_a, rows_b, "arches", "lammps", os.path.join(out, "compare"),
                     f"arches vs LAMMPS, Gamma = {args.gamma}", checks, notes)
        log(f"wrote {md}")
        print(open(md).read())
    return 0


def cmd_compare(args):
    labels = args.labels.split(",")
    la, lb = labels[0], labels[1]
    lc = labels[2] if len(labels) > 2 else "baseline"
    md = compare(read_rows(args.a), read_rows(args.b), la, lb, args.out, args.title or f"{la} vs {lb}",
                 rows_c=read_rows(args.baseline) if args.baseline else None, label_c=lc)
    print(open(md).read())
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="start, arches, LAMMPS, measures, comparison")
    r.add_argument("--out", required=True)
    r.add_argument("--gamma", type=float, default=4.93)
    r.add_argument("--taps", type=int, default=20)
    r.add_argument("--start", help="LAMMPS data file to start from (default: make one)")
    r.add_argument("--seed", type=int, default=11, help="deposition seed of the made start")
    r.add_argument("--start-gamma", type=float, default=4.93, help="Gamma of the made start's one tap")
    r.add_argument("--grains", type=int, default=512)
    r.add_argument("--box-width", type=float, default=12.39)
    r.add_argument("--arches", default=os.path.join(REPO, "build", "bin", "arches"))
    r.add_argument("--lmp", default="lmp")
    r.add_argument("--set", action="append", default=[], help="arches --set KEY=VALUE (repeatable)")
    r.add_argument("--lammps-var", action="append", default=[], help="LAMMPS -var NAME=VALUE (repeatable)")
    r.add_argument("--no-arches", action="store_true")
    r.add_argument("--no-lammps", action="store_true")
    c = sub.add_parser("compare", help="compare two measure tables")
    c.add_argument("a")
    c.add_argument("b")
    c.add_argument("--labels", default="a,b", help="NAME_A,NAME_B[,NAME_BASELINE]")
    c.add_argument("--baseline", help="a third measure table, compared with A as the chance difference")
    c.add_argument("--out", required=True, help="output prefix (PREFIX.csv, PREFIX.md)")
    c.add_argument("--title")
    lo = sub.add_parser("loads", help="wall loads and Janssen K chain by chain")
    lo.add_argument("chains", nargs="+", help="NAME=arches:RUN_DIR or NAME=lammps:LAMMPS_DIR")
    lo.add_argument("--out", required=True, help="output prefix (PREFIX.csv, PREFIX.md)")
    args = ap.parse_args()
    return {"run": cmd_run, "compare": cmd_compare, "loads": cmd_loads}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
