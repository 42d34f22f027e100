# SPDX-License-Identifier: MIT
"""Speedup over librsr's A* against optimal path length, per set and
neighbourhood: the paper's Figure 3. Reads instances.csv; writes
speedup-length-4.png and speedup-length-8.png. Like the paper, instances
whose start and goal share a rectangle are left out."""
import numpy as np

import common
from common import plt

BINS = 10  # equal-count bins of path length


def binned_speedup(cost, t_base, t_var):
    """(mean cost, sum base time / sum variant time) per equal-count bin."""
    order = np.argsort(cost)
    xs, ys = [], []
    for chunk in np.array_split(order, min(BINS, len(order))):
        if len(chunk) == 0:
            continue
        xs.append(cost[chunk].mean())
        ys.append(t_base[chunk].sum() / max(t_var[chunk].sum(), 1e-9))
    return xs, ys


def main():
    results, out = common.args()
    rows = [r for r in common.read_csv(results + "/instances.csv") if r["same_rect"] == "0"]
    for nb in ("4", "8"):
        mine = [r for r in rows if r["nb"] == nb]
        sets = common.ordered_sets(r["set"] for r in mine)
        if not sets:
            continue
        fig, axes = common.grid(len(sets))
        for ax, name in zip(axes, sets):
            sel = [r for r in mine if r["set"] == name]
            cost = np.array([float(r["cost"]) for r in sel])
            base = np.array([float(r["t_astar"]) for r in sel])
            for key, label in common.VARIANTS:
                if key == "astar":
                    continue
                t = np.array([float(r["t_" + key]) for r in sel])
                xs, ys = binned_speedup(cost, base, t)
                if key.startswith("err"):
                    label = nb + label
                ax.plot(xs, ys, marker="o", ms=3,
                        ls="--" if key == "textbook" else "-", label=label)
            ax.axhline(1.0, color="grey", lw=0.8)
            ax.set_title("%s (%d instances)" % (name, len(sel)))
            ax.set_xlabel("optimal path length")
            ax.set_ylabel("speedup over librsr A*")
            ax.set_yscale("log")
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle("%s-connected: speedup (average time ratio) by path length" % nb)
        common.save(fig, out, "speedup-length-%s.png" % nb)


if __name__ == "__main__":
    main()
