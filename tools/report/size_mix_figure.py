#!/usr/bin/env python3
"""phi, psi6 and the in-arch fraction against Gamma, monodisperse runs against
bidisperse ones (docs/model.md, section 1a): what mixing two sizes does to the tapped
steady state. Reads each run's analysis.json; writes OUT/NAME.<format>.

  size_mix_figure.py --mono DIR [DIR ...] --mix DIR [DIR ...] --out OUT [--name size_mix] [--format png]
"""
import argparse
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_env  # noqa: E402  (before numpy: see there)

report_env.require_plotting("size_mix_figure")
from arches_report import size_mix  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mono", nargs="+", required=True, help="analysed monodisperse run directories")
    p.add_argument("--mix", nargs="+", required=True, help="analysed bidisperse (or polydisperse) run directories")
    p.add_argument("--out", required=True, help="directory for the figure")
    p.add_argument("--name", default="size_mix")
    p.add_argument("--format", default="png", help="comma-separated among png, svg, pdf")
    a = p.parse_args(argv)
    for d in a.mono + a.mix:
        if not os.path.isfile(os.path.join(d, "analysis.json")):
            sys.stderr.write("size_mix_figure: error: %s: no analysis.json (run `arches analyze` on it)\n" % d)
            return 1
    os.makedirs(a.out, exist_ok=True)
    files, _ = size_mix.draw(a.mono, a.mix, a.out, a.name, a.format.split(","))
    for f in files:
        print("size_mix_figure: " + os.path.join(a.out, f))
    return 0


if __name__ == "__main__":
    sys.exit(main())
