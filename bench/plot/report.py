# SPDX-License-Identifier: MIT
"""Writes doc/benchmarks.md from the CSVs of rsr-bench and the hand-written
analysis in bench/plot/benchmarks-notes.md.

usage: report.py RESULTS_DIR OUT_MD

The notes file holds the prose; each line `@NAME@` in it is replaced by the
table of that name (see TABLES below), so the numbers always come from the
results while the explanations stay written by a person."""
import os
import sys

import common

HERE = os.path.dirname(os.path.abspath(__file__))

# The paper's figures (Harabor, Botea & Kilby 2011), from its text and tables.
PAPER_TABLE1 = {  # set: (avg nodes, avg edges, RSR preprocessing in seconds)
    "adaptive-depth": (8765, 32773, 0.10),
    "bgmaps": (4507, 16557, 0.65),
    "rooms256": (51437, 166417, 0.39),
}
PAPER_SPEEDUP_4 = {"bgmaps": "2.8", "rooms256": "18.2"}  # Table 2, RSR, 4-connected
WARTHOG_ASTAR_US = {"dao": 1300, "bg512": 1300, "rooms": 4400}  # issue 2
WARTHOG_JPS_US = {"rooms": (180, 84), "dao": (55, 28), "bg512": (16, 6.5)}  # issue 3
SET_LABEL = {"adaptive-depth": "Adaptive Depth", "bgmaps": "Baldur's Gate (bgmaps)",
             "rooms256": "Rooms (rooms256)"}


def load(results, name):
    path = os.path.join(results, name)
    return common.read_csv(path) if os.path.exists(path) else []


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def f(x, digits=1):
    return "%.*f" % (digits, float(x))


class Results:
    def __init__(self, results):
        self.summary = load(results, "summary.csv")
        self.scaling = load(results, "scaling.csv")
        self.updates = load(results, "updates.csv")
        self.threads = load(results, "threads.csv")
        self.instances = load(results, "instances.csv")
        machine = os.path.join(results, "machine.txt")
        self.machine = open(machine).read().strip() if os.path.exists(machine) else "(unknown)"

    def row(self, set_name, nb, variant):
        for r in self.summary:
            if r["set"] == set_name and r["nb"] == str(nb) and r["variant"] == variant:
                return r
        return None

    def sets(self):
        return common.ordered_sets(r["set"] for r in self.summary)


def t_headline(res):
    rows = []
    for s in res.sets():
        cells = [s]
        for nb in (4, 8):
            a, r = res.row(s, nb, "astar"), res.row(s, nb, "rsr")
            if not a or not r:
                cells += ["", "", ""]
                continue
            cells += [f(a["avg_us"]), f(r["avg_us"]), "**%s** (%s)" % (f(r["speedup_excl"], 2),
                                                                     f(r["speedup"], 2))]
        rows.append(cells + [res.row(s, 8, "rsr")["instances"] if res.row(s, 8, "rsr") else ""])
    return table(["set", "4: A* us", "4: RSR us", "4: speedup", "8: A* us", "8: RSR us",
                  "8: speedup", "instances"], rows)


def t_table1(res):
    rows = []
    for scale in ("", ":x3"):
        for base, (nodes, edges, secs) in PAPER_TABLE1.items():
            s = base + scale
            r = res.row(s, 8, "rsr")
            r4 = res.row(s, 4, "rsr")
            if not r:
                continue
            paper = (str(nodes), str(edges), f(secs * 1e3, 0)) if not scale else ("", "", "")
            rows.append([SET_LABEL[base] + (" x3" if scale else ""), r["maps"], paper[0],
                         f(r["free_cells"], 0), paper[1], paper[2],
                         f(r4["prep_ms"], 2) if r4 else "", f(r["prep_ms"], 2),
                         f(r["prep_max_ms"], 1), f(r["rectangles"], 0), f(r["retained"], 0),
                         f(float(r["memory_bytes"]) / 1024, 0),
                         f(float(r["memory_bytes"]) / float(r["cells"]), 1)])
    return table(["set", "maps", "paper: avg nodes", "ours: avg free cells", "paper: avg edges",
                  "paper: preproc ms", "ours: preproc ms 4-conn", "ours: preproc ms 8-conn",
                  "ours: max ms", "rectangles", "retained (8)", "memory KiB", "bytes/cell"],
                 rows)


def best_bin(res, set_name, nb):
    """RSR's largest speedup over the 10 equal-count path-length bins of
    speedup_length.py (same-rectangle instances left out), as the paper's
    "up to" figures read off its Figure 3."""
    sel = sorted((r for r in res.instances if r["set"] == set_name and r["nb"] == str(nb)
                  and r["same_rect"] == "0"), key=lambda r: float(r["cost"]))
    if not sel:
        return ""
    size = -(-len(sel) // 10)
    best = 0.0
    for i in range(0, len(sel), size):
        chunk = sel[i:i + size]
        best = max(best, sum(float(r["t_astar"]) for r in chunk) /
                   max(sum(float(r["t_rsr"]) for r in chunk), 1e-9))
    return f(best, 1)


def t_table2(res):
    rows = []
    for scale in ("", ":x3"):
        for base in PAPER_TABLE1:
            s = base + scale
            if not res.row(s, 4, "rsr"):
                continue
            cells = [SET_LABEL[base] + (" x3" if scale else "")]
            for v in ("err", "err_pr", "err_op", "rsr"):
                cells.append(f(res.row(s, 4, v)["speedup_excl"], 2))
            if scale:
                paper = "up to 38 (best of all x3 sets)" if base == "rooms256" else "figure only"
            else:
                paper = PAPER_SPEEDUP_4.get(base, "figure only")
            cells += [paper, best_bin(res, s, 4)]
            r8 = res.row(s, 8, "rsr")
            cells += [f(r8["speedup_excl"], 2) if r8 else "", best_bin(res, s, 8)]
            rows.append(cells)
    return table(["set", "4ERR", "4ERR+PR", "4ERR+OP", "RSR 4-conn", "paper RSR 4-conn",
                  "RSR 4-conn, best length bin", "RSR 8-conn", "RSR 8-conn, best length bin"],
                 rows)


def t_variants(res):
    out = []
    for s in res.sets():
        for nb in (4, 8):
            rows = []
            for key, label in common.VARIANTS:
                r = res.row(s, nb, key)
                if not r:
                    continue
                if key.startswith("err"):
                    label = str(nb) + label
                per = float(r["avg_us"]) * 1e3 / max(float(r["expanded"]), 1.0)
                rows.append([label, f(r["avg_us"]), f(r["median_us"]), f(r["speedup"], 2),
                             f(r["speedup_excl"], 2), f(r["expanded"], 0), f(per, 0)])
            if not rows:
                continue
            r = res.row(s, nb, "rsr")
            out.append("**%s, %d-connected** (%s maps, %s instances, %s with start and goal in "
                       "one rectangle; retained nodes %s with PR, %s without)\n" %
                       (s, nb, r["maps"], r["instances"], r["same_rect"], f(r["retained"], 0),
                        f(r["retained_nopr"], 0)))
            out.append(table(["variant", "avg us", "median us", "speedup", "speedup excl.",
                              "expanded", "ns per expansion"], rows))
            out.append("")
    return "\n".join(out)


def t_astar(res):
    rows = []
    for s in res.sets():
        for nb in (4, 8):
            a, t = res.row(s, nb, "astar"), res.row(s, nb, "textbook")
            if not a or not t:
                continue
            ref = WARTHOG_ASTAR_US.get(s, "") if nb == 8 and ":" not in s else ""
            rows.append([s, nb, f(t["avg_us"]), f(a["avg_us"]),
                         f(float(t["avg_us"]) / float(a["avg_us"]), 2), f(t["expanded"], 0),
                         f(a["expanded"], 0), ref])
    return table(["set", "nb", "textbook A* us", "librsr A* us", "librsr faster by",
                  "textbook expanded", "librsr expanded", "Warthog A* us (issue 2)"], rows)


def t_jps(res):
    rows = []
    for s, (jps, jps2) in WARTHOG_JPS_US.items():
        r = res.row(s, 8, "rsr")
        if not r:
            continue
        rows.append([s, f(r["avg_us"]), f(r["median_us"]), jps, jps2,
                     f(float(r["avg_us"]) / jps, 1)])
    return table(["set (8-connected)", "RSR avg us", "RSR median us", "Warthog JPS us",
                  "Warthog JPS2+ us", "RSR / JPS"], rows)


def t_scaling(res):
    rows = [[r["set"], r["map"], r["nb"], "x" + r["scale"], "%sx%s" % (r["width"], r["height"]),
             f(r["prep_ms"], 1), f(int(r["memory_bytes"]) / 2**20, 1),
             f(int(r["memory_bytes"]) / float(r["cells"]), 1), r["retained"], f(r["astar_us"]),
             f(r["rsr_us"]), f(r["speedup"], 2)] for r in res.scaling]
    return table(["set", "map", "nb", "scale", "size", "preproc ms", "memory MiB", "bytes/cell",
                  "retained", "A* us", "RSR us", "speedup"], rows)


def t_updates(res):
    rows = []
    for r in res.updates:
        med = float(r["median_us"])
        rows.append([r["set"], r["map"], r["nb"], f(med, 2), f(r["p99_us"], 1),
                     f(r["median_block_us"], 2), f(r["median_free_us"], 2),
                     f(r["preprocess_ms"], 2), "%.0fx" % (float(r["preprocess_ms"]) * 1e3 / med)
                     if med > 0 else "", r["retained_churned"], r["retained_fresh"],
                     f(float(r["astar_us"]) / float(r["rsr_churned_us"]), 2),
                     f(float(r["astar_us"]) / float(r["rsr_fresh_us"]), 2)])
    return table(["set", "map", "nb", "update median us", "update p99 us", "block median",
                  "free median", "full preprocess ms", "preprocess / update", "retained after churn",
                  "retained fresh", "speedup after churn", "speedup fresh"], rows)


def t_threads(res):
    rows = []
    for r in res.threads:
        one = [x for x in res.threads if (x["set"], x["nb"], x["algorithm"], x["threads"]) ==
               (r["set"], r["nb"], r["algorithm"], "1")]
        scale = float(r["queries_per_s"]) / float(one[0]["queries_per_s"]) if one else 0
        rows.append([r["set"], r["nb"], r["algorithm"], r["threads"], r["queries"],
                     f(r["queries_per_s"], 0), f(scale, 2)])
    return table(["set", "nb", "algorithm", "threads", "queries", "queries/s", "vs 1 thread"],
                 rows)


TABLES = {"HEADLINE": t_headline, "TABLE1": t_table1, "TABLE2": t_table2,
          "VARIANTS": t_variants, "ASTAR": t_astar, "JPS": t_jps, "SCALING": t_scaling,
          "UPDATES": t_updates, "THREADS": t_threads,
          "MACHINE": lambda res: "```\n" + res.machine + "\n```"}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: report.py RESULTS_DIR OUT_MD")
    res = Results(sys.argv[1])
    lines = []
    for line in open(os.path.join(HERE, "benchmarks-notes.md")):
        key = line.strip()
        if key.startswith("@") and key.endswith("@") and key[1:-1] in TABLES:
            lines.append(TABLES[key[1:-1]](res) + "\n")
        else:
            lines.append(line)
    with open(sys.argv[2], "w") as out:
        out.write("".join(lines))
    print("wrote", sys.argv[2])


if __name__ == "__main__":
    main()
