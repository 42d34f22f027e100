# SPDX-License-Identifier: MIT
"""Shared helpers of the plot scripts: CSV reading and figure saving."""
import csv
import os
import sys

try:  # the plots need it; report.py, which reads only the CSVs, does not
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt  # noqa: E402
except ImportError:
    plt = None

# The order sets appear in, Moving AI first, then the paper's (plain, x3).
SET_ORDER = ["dao", "bg512", "rooms", "random", "mazes",
             "adaptive-depth", "bgmaps", "rooms256",
             "adaptive-depth:x3", "bgmaps:x3", "rooms256:x3"]

# Variant keys of rsr-bench (bench/variants.hpp) and how the plots name them.
VARIANTS = [("textbook", "textbook A*"), ("astar", "librsr A*"), ("err", "ERR"),
            ("err_pr", "ERR+PR"), ("err_op", "ERR+OP"), ("rsr", "RSR")]


def read_csv(path):
    """Rows of a CSV file as dicts; numbers stay strings (callers convert).
    A cut-off last row (an interrupted run) is dropped."""
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f) if None not in r.values() and "" not in r.values()]


def ordered_sets(names):
    """Known sets in SET_ORDER, then any others alphabetically."""
    names = set(names)
    known = [s for s in SET_ORDER if s in names]
    return known + sorted(names - set(known))


def args():
    """RESULTS_DIR and OUT_DIR from the command line."""
    if len(sys.argv) != 3:
        sys.exit("usage: %s RESULTS_DIR OUT_DIR" % os.path.basename(sys.argv[0]))
    os.makedirs(sys.argv[2], exist_ok=True)
    return sys.argv[1], sys.argv[2]


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    print("wrote", path)


def grid(n, width=4.0, height=3.0, cols=4):
    """A figure with n subplots in rows of `cols`, surplus axes hidden."""
    rows = (n + cols - 1) // cols
    cols = min(cols, n)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False,
                             constrained_layout=True)
    flat = [a for row in axes for a in row]
    for a in flat[n:]:
        a.set_visible(False)
    return fig, flat[:n]
