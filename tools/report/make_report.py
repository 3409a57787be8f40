#!/usr/bin/env python3
"""Renders Figs. 1-7 and the reproduction report from arches run directories.
Usually called by `arches report DIR [DIR2 ...] [--out REPORT_DIR] [--format png,svg]`."""
import os
import sys

sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_env  # noqa: E402  (before numpy: see there)

report_env.require_plotting("arches report")
from arches_report.main import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
