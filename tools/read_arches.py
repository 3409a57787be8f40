#!/usr/bin/env python3
"""Read arches run outputs with numpy (format: docs/outputs.md).

    import read_arches as ra
    taps = ra.read_taps("results/quick/point_002/replica_000/taps.csv")     # structured array
    for frame in ra.read_configurations("results/quick/point_002/replica_000/configurations.bin"):
        frame["tap"], frame["grains"]["x"], frame["contacts"]["fn"]

Every chain (Gamma point k, replica r) has its own directory DIR/point_k/replica_r.
Command line: python3 tools/read_arches.py DIR/point_000/replica_000   (prints a short summary)
"""
import sys

import numpy as np

HEADER = np.dtype([
    ("magic", "S8"), ("point", "<i4"), ("tap", "<i4"), ("step", "<i8"), ("time", "<f8"),
    ("gamma", "<f8"), ("box_width", "<f8"), ("box_z", "<f8"), ("grain_diameter", "<f8"),
    ("n_grains", "<i4"), ("n_contacts", "<i4"),
])
GRAIN = np.dtype([("x", "<f8"), ("z", "<f8"), ("theta", "<f8"), ("vx", "<f8"), ("vz", "<f8"), ("omega", "<f8")])
# Version 2 frames (a polydisperse pile) add each grain's diameter [d] and mass [m].
SIZED_GRAIN = np.dtype(GRAIN.descr + [("diameter", "<f8"), ("mass", "<f8")])
CONTACT = np.dtype([
    ("i", "<i4"), ("j", "<i4"), ("px", "<f8"), ("pz", "<f8"), ("nx", "<f8"), ("nz", "<f8"),
    ("overlap", "<f8"), ("zeta", "<f8"), ("fn", "<f8"), ("ft", "<f8"),
    ("formed_step", "<i8"), ("formed_order", "<u8"), ("sliding", "u1"), ("pad", "V7"),
])
assert HEADER.itemsize == 72 and GRAIN.itemsize == 48 and SIZED_GRAIN.itemsize == 64 and CONTACT.itemsize == 96
WALL_IDS = {-1: "floor", -2: "left wall", -3: "right wall"}
# Ids <= FIRST_BODY_ID name an application's body (a b2World embedding's fixture child k is -16 - k).
FIRST_BODY_ID = -16


def read_configurations(path):
    """Yields one dict per recorded tap: header fields, 'grains' and 'contacts' arrays.
    Grains of a polydisperse frame (magic ARCHCFG2) have 'diameter' and 'mass' columns too."""
    data = np.fromfile(path, dtype=np.uint8)
    pos = 0
    while pos < data.size:
        head = np.frombuffer(data, HEADER, count=1, offset=pos)[0]
        if head["magic"] not in (b"ARCHCFG1", b"ARCHCFG2"):
            raise ValueError(f"{path}: bad frame magic at byte {pos}")
        grain = SIZED_GRAIN if head["magic"] == b"ARCHCFG2" else GRAIN
        pos += HEADER.itemsize
        n, c = int(head["n_grains"]), int(head["n_contacts"])
        grains = np.frombuffer(data, grain, count=n, offset=pos)
        pos += n * grain.itemsize
        contacts = np.frombuffer(data, CONTACT, count=c, offset=pos)
        pos += c * CONTACT.itemsize
        frame = {name: head[name].item() for name in HEADER.names if name != "magic"}
        frame["grains"], frame["contacts"] = grains, contacts
        yield frame


def read_taps(path):
    """The per-tap table as a numpy structured array (columns named as in the header)."""
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="ascii")


def main(chain_dir):
    point_dir = chain_dir
    taps = read_taps(f"{point_dir}/taps.csv")
    rec = taps[taps["recorded"] == 1]
    print(f"{point_dir}: {len(taps)} taps, {len(rec)} recorded, {int(taps['capped'].sum())} capped")
    if len(rec):
        print(f"  phi = {rec['phi'].mean():.4f} +- {rec['phi'].std(ddof=1) if len(rec) > 1 else 0:.4f} (std)")
    try:
        frames = list(read_configurations(f"{point_dir}/configurations.bin"))
    except FileNotFoundError:
        frames = []
    if frames:
        f = frames[-1]
        walls = int((f["contacts"]["j"] < 0).sum())
        print(f"  {len(frames)} configurations; last: tap {f['tap']}, {f['n_grains']} grains, "
              f"{f['n_contacts']} contacts ({walls} with walls), mean F_n = {f['contacts']['fn'].mean():.3f} mg")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
