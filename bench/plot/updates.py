# SPDX-License-Identifier: MIT
"""Median and 99th-percentile rsr_update_cell time against a full
rsr_preprocess, per map. Reads updates.csv; writes updates.png."""
import common
from common import plt


def main():
    results, out = common.args()
    rows = common.read_csv(results + "/updates.csv")
    labels = ["%s %s\n%s-conn" % (r["set"], r["map"].replace(".map", ""), r["nb"]) for r in rows]
    xs = range(len(rows))
    fig, ax = plt.subplots(figsize=(max(8, 0.45 * len(rows)), 4.5))
    ax.bar([x - 0.27 for x in xs], [float(r["median_us"]) for r in rows], 0.27, label="update, median")
    ax.bar(xs, [float(r["p99_us"]) for r in rows], 0.27, label="update, 99th percentile")
    ax.bar([x + 0.27 for x in xs], [float(r["preprocess_ms"]) * 1e3 for r in rows], 0.27,
           label="full rsr_preprocess")
    ax.set_yscale("log")
    ax.set_ylabel("microseconds")
    ax.set_xticks(list(xs))
    ax.set_xticklabels(labels, rotation=90, fontsize=6)
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", which="both", alpha=0.3)
    ax.set_title("One rsr_update_cell (random toggles) vs a full preprocess")
    common.save(fig, out, "updates.png")


if __name__ == "__main__":
    main()
