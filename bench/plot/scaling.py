# SPDX-License-Identifier: MIT
"""Query time, preprocessing time and memory against cell count for maps
scaled x1, x2, x4, x8. Reads scaling.csv; writes scaling.png."""
import common
from common import plt


def main():
    results, out = common.args()
    rows = common.read_csv(results + "/scaling.csv")
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.5), constrained_layout=True)
    series = sorted({(r["set"], r["map"], r["nb"]) for r in rows})
    for s, m, nb in series:
        sel = sorted((r for r in rows if (r["set"], r["map"], r["nb"]) == (s, m, nb)),
                     key=lambda r: int(r["cells"]))
        cells = [int(r["cells"]) for r in sel]
        tag = "%s %s-conn" % (s, nb)
        line = axes[0].plot(cells, [float(r["rsr_us"]) for r in sel], marker="o", label="RSR " + tag)
        axes[0].plot(cells, [float(r["astar_us"]) for r in sel], marker="x", ls="--",
                     color=line[0].get_color(), label="A* " + tag)
        axes[1].plot(cells, [float(r["prep_ms"]) for r in sel], marker="o", label=tag)
        axes[2].plot(cells, [int(r["memory_bytes"]) / 2**20 for r in sel], marker="o", label=tag)
        axes[2].plot(cells, [int(r["grid_memory_bytes"]) / 2**20 for r in sel], ls=":",
                     color=line[0].get_color())
    titles = ["average query time (us)", "rsr_preprocess (ms)",
              "map memory (MiB; dotted: grid alone)"]
    for ax, title in zip(axes, titles):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("cells (width x height)")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=6)
    axes[1].legend(fontsize=7)
    fig.suptitle("Growth with map size (the same maps scaled x1, x2, x4, x8)")
    common.save(fig, out, "scaling.png")


if __name__ == "__main__":
    main()
