#!/usr/bin/env python3
"""Renders Figs. 1-7 and the reproduction report from arches run directories.
Usually called by `arches report DIR [DIR2 ...] [--out REPORT_DIR] [--format png,svg]`."""
import os
import sys

sys.dont_write_bytecode = True  # keep the source tree clean
# numpy picks its SIMD kernels (exp, log, sin, ...) by the CPU it runs on, and the
# AVX-512 ones round differently in the last bit from the AVX2 and SSE ones: the
# same report then rasterises to other PNG bytes on an AVX-512 machine (seen: Fig. 5
# of docs/results/quick, 5 bytes). Every kernel above numpy's baseline is switched
# off before numpy is imported, so a published report regenerates byte for byte
# on any x86-64 machine (`publish_results.py --check`). These are the features
# Debian's numpy 1.24 dispatches; a name a build does not dispatch only warns.
os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", "SSSE3 SSE41 POPCNT SSE42 AVX F16C FMA3 AVX2 AVX512F AVX512CD "
                      "AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
except ImportError as e:
    sys.stderr.write("arches report: error: %s needs numpy and matplotlib (%s); on Debian: "
                     "apt-get install python3-numpy python3-matplotlib\n" % (sys.executable, e))
    sys.exit(3)
from arches_report.main import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
