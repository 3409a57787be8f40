"""Imported first by the report's scripts, before numpy: pins numpy's SIMD kernels to
its baseline and puts arches_report on the path.

numpy picks its SIMD kernels (exp, log, sin, ...) by the CPU it runs on, and the
AVX-512 ones round differently in the last bit from the AVX2 and SSE ones: the same
report then rasterises to other PNG bytes on an AVX-512 machine (seen: Fig. 5 of
docs/results/quick, 5 bytes). Every kernel above numpy's baseline is switched off
before numpy is imported, so a published figure regenerates byte for byte on any
x86-64 machine (`publish_results.py --check`). These are the features Debian's numpy
1.24 dispatches; a name a build does not dispatch only warns."""
import os
import sys

sys.dont_write_bytecode = True  # keep the source tree clean
os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", "SSSE3 SSE41 POPCNT SSE42 AVX F16C FMA3 AVX2 AVX512F AVX512CD "
                      "AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def require_plotting(program):
    """Exits 3 with the Debian packages to install if numpy or matplotlib is missing."""
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
    except ImportError as e:
        sys.stderr.write("%s: error: %s needs numpy and matplotlib (%s); on Debian: "
                         "apt-get install python3-numpy python3-matplotlib\n" % (program, sys.executable, e))
        sys.exit(3)
