#!/usr/bin/env python3
"""phi, psi6 and the in-arch fraction against Gamma, monodisperse runs against
bidisperse ones (docs/model.md, section 1a): what mixing two sizes does to the tapped
steady state. Reads each run's analysis.json; writes OUT/NAME.<format>.

  size_mix_figure.py --mono DIR [DIR ...] --mix DIR [DIR ...] --out OUT [--name size_mix] [--format png]
  size_mix_figure.py --mono ... --mix ... --check FILE.png
      renders the figure into a temporary directory and compares it byte for byte with FILE.png
      (exit 1 if it differs): the committed docs/img/size_mix.png is what its inputs give.
"""
import argparse
import filecmp
import os
import sys
import tempfile

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_env  # noqa: E402  (before numpy: see there)

report_env.require_plotting("size_mix_figure")
from arches_report import size_mix  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mono", nargs="+", required=True, help="analysed monodisperse run directories")
    p.add_argument("--mix", nargs="+", required=True, help="analysed bidisperse (or polydisperse) run directories")
    p.add_argument("--out", help="directory for the figure")
    p.add_argument("--check", help="a committed PNG to compare a fresh rendering with")
    p.add_argument("--name", default="size_mix")
    p.add_argument("--format", default="png", help="comma-separated among png, svg, pdf")
    a = p.parse_args(argv)
    for d in a.mono + a.mix:
        if not os.path.isfile(os.path.join(d, "analysis.json")):
            sys.stderr.write("size_mix_figure: error: %s: no analysis.json (run `arches analyze` on it)\n" % d)
            return 1
    if a.check:
        with tempfile.TemporaryDirectory() as tmp:
            files, _ = size_mix.draw(a.mono, a.mix, tmp, "check", ["png"])
            if not filecmp.cmp(os.path.join(tmp, files[0]), a.check, shallow=False):
                sys.stderr.write("size_mix_figure: error: %s differs from the figure its inputs give now "
                                 "(render it again with --out)\n" % a.check)
                return 1
        print("size_mix_figure: %s regenerates byte for byte" % a.check)
        return 0
    if not a.out:
        sys.stderr.write("size_mix_figure: error: give --out DIR (or --check FILE)\n")
        return 2
    os.makedirs(a.out, exist_ok=True)
    files, _ = size_mix.draw(a.mono, a.mix, a.out, a.name, a.format.split(","))
    for f in files:
        print("size_mix_figure: " + os.path.join(a.out, f))
    return 0


if __name__ == "__main__":
    sys.exit(main())
