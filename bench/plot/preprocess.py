# SPDX-License-Identifier: MIT
"""Preprocessing time against map size, one point per map, per set and
neighbourhood. Reads maps.csv; writes preprocess-size.png."""
import common
from common import plt


def main():
    results, out = common.args()
    rows = common.read_csv(results + "/maps.csv")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), squeeze=False, constrained_layout=True)
    for ax, nb in zip(axes[0], ("4", "8")):
        mine = [r for r in rows if r["nb"] == nb]
        for name in common.ordered_sets(r["set"] for r in mine):
            sel = [r for r in mine if r["set"] == name]
            ax.scatter([int(r["free_cells"]) for r in sel], [float(r["prep_ms"]) for r in sel],
                       s=8, alpha=0.6, label=name)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("free cells")
        ax.set_ylabel("rsr_preprocess (ms)")
        ax.set_title("%s-connected" % nb)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, markerscale=2)
    fig.suptitle("Preprocessing time against map size (one point per map)")
    common.save(fig, out, "preprocess-size.png")


if __name__ == "__main__":
    main()
