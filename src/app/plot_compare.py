#!/usr/bin/python3
"""Plots of a `rigd compare` run: plot_compare.py OUT_DIR

The entry point `rigd compare --plots` runs; the plotting itself is rigd_plot.py's `compare`
(installed beside this file), which documents the input and the figures. Exit codes: 0 plots
written, 2 bad arguments or input, 3 matplotlib missing.
"""

import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the sources or in /usr/share
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import rigd_plot  # noqa: E402  (found through the path set just above)

if __name__ == "__main__":
    sys.exit(rigd_plot.compare_main(os.path.basename(sys.argv[0]), sys.argv[1:]))
