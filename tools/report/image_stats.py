#!/usr/bin/env python3
"""Prints one JSON line per PNG: pixel size, grey-level variance and the fraction
of coloured pixels. Used by tests/cli/test_report.cpp to tell a real plot from a
blank (or axes-only) image. Usage: image_stats.py FILE.png [...]"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

for path in sys.argv[1:]:
    img = mpimg.imread(path)  # floats in [0, 1], H x W x (3|4)
    rgb = img[..., :3] if img.ndim == 3 else np.repeat(img[..., None], 3, axis=2)
    grey = rgb.mean(axis=2)
    chroma = rgb.max(axis=2) - rgb.min(axis=2)
    print(json.dumps({"file": path, "width": int(img.shape[1]), "height": int(img.shape[0]),
                      "grey_variance": float(grey.var()),
                      "coloured_fraction": float(np.mean(chroma > 0.25)),
                      "non_white_fraction": float(np.mean(grey < 0.95))}))
