# SPDX-License-Identifier: MIT
"""Nodes expanded by librsr's A* against RSR, one point per instance, per
set. Reads instances.csv; writes nodes-expanded-4.png and -8.png."""
import numpy as np

import common
from common import plt

MAX_POINTS = 3000  # per panel, a deterministic subsample keeps files small


def main():
    results, out = common.args()
    rows = common.read_csv(results + "/instances.csv")
    for nb in ("4", "8"):
        mine = [r for r in rows if r["nb"] == nb]
        sets = common.ordered_sets(r["set"] for r in mine)
        if not sets:
            continue
        fig, axes = common.grid(len(sets), width=3.6, height=3.4)
        for ax, name in zip(axes, sets):
            sel = [r for r in mine if r["set"] == name]
            sel = sel[::max(1, len(sel) // MAX_POINTS)]
            a = np.array([max(1, int(r["e_astar"])) for r in sel])
            b = np.array([max(1, int(r["e_rsr"])) for r in sel])
            ax.scatter(a, b, s=3, alpha=0.4)
            top = max(a.max(), b.max())
            ax.plot([1, top], [1, top], color="grey", lw=0.8)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title("%s: median ratio %.1f" % (name, float(np.median(a / b))))
            ax.set_xlabel("A* expanded")
            ax.set_ylabel("RSR expanded")
            ax.grid(True, which="both", alpha=0.3)
        fig.suptitle("%s-connected: nodes expanded, librsr A* vs RSR" % nb)
        common.save(fig, out, "nodes-expanded-%s.png" % nb)


if __name__ == "__main__":
    main()
