# SPDX-License-Identifier: MIT
"""Fills the measured tables of doc/benchmarks.md from the results of
bench/plot/regenerate.sh.

usage: report.py RESULTS_DIR PAGE_MD

The page is its own template: every table that the results hold sits
between a line `<!-- table NAME -->` and a line `<!-- end NAME -->`, and
is replaced in place by the table of that name (see TABLES below); the
prose around it and the tables of measurements that regenerate.sh does not
make (a peer's harness, rsr-bench-large, scratch drivers) stay as written. A
name whose results are missing keeps what the page held."""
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
# Warthog's A*, as its authors published it (every 20th row, another machine).
WARTHOG_ASTAR_US = {"dao": 1300, "bg512": 1300, "rooms": 4400}
MOVING_AI = ["dao", "bg512", "rooms", "random", "mazes"]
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
        self.maps = load(results, "maps.csv")
        self.scaling = load(results, "scaling.csv")
        self.updates = load(results, "updates.csv")
        self.threads = load(results, "threads.csv")
        self.instances = load(results, "instances.csv")
        # Every 20th row, 8-connected (regenerate.sh's first command).
        self.every20 = load(os.path.join(results, "every20"), "summary.csv")
        # A peer's figures, when someone ran it on the same rows: set,algorithm,mean_us.
        self.warthog = load(results, "warthog.csv")
        self.update_sets = {}  # (set, nb) -> (median, p99) of all the set's updates
        text = os.path.join(results, "updates.txt")
        if os.path.exists(text):
            for line in open(text):
                w = line.split()
                if len(w) >= 5 and w[1] == "ALL":
                    self.update_sets[(w[0], w[2])] = (float(w[3]), float(w[4]))
        machine = os.path.join(results, "machine.txt")
        self.machine = open(machine).read().strip() if os.path.exists(machine) else ""
        # regenerate.sh's machine.txt: "date: ...", "commit: ...", then "  NAME: COMMAND".
        self.info, self.commands = {}, {}
        for line in self.machine.splitlines():
            key, _, value = line.strip().partition(": ")
            (self.commands if line.startswith("  ") else self.info)[key] = value

    def provenance(self, command):
        """The line above a filled table: its commit, date and command."""
        return "Commit %s, %s: `%s`.\n\n" % (self.info.get("commit", "unknown"),
                                           self.info.get("date", "date unknown"),
                                           self.commands.get(command, "command unknown"))

    def row(self, set_name, nb, variant, rows=None):
        for r in (self.summary if rows is None else rows):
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
                  "textbook expanded", "librsr expanded", "Warthog A* us (published)"], rows)


def us(x):
    """A mean time in us, to three significant figures."""
    x = float(x)
    return "%.0f" % x if x >= 100 else "%.1f" % x if x >= 10 else "%.2f" % x if x < 1 else "%.1f" % x


def ratio(x):
    return "%.3f" % x if x < 0.1 else "%.2f" % x


JUMPERS = [("jps", "JPS"), ("jps_plus", "JPS+"), ("jps_pruned", "JPS pruned"),
           ("landmarks", "JPS landmarks")]


def t_searches8(res):
    """Every search side by side, 8-connected, every 20th row."""
    if not res.every20:
        return None
    peer = {(r["set"], r["algorithm"]): float(r["mean_us"]) for r in res.warthog}
    header = ["set", "librsr A*", "RSR"] + [l for _, l in JUMPERS] + ["**default**"]
    if peer:
        header += ["Warthog JPS2", "JPS2+"]
    header += ["JPS / default"] + (["default / JPS2+"] if peer else [])
    rows = []
    for s in MOVING_AI:
        get = lambda v: res.row(s, 8, v, res.every20)
        if not get("default"):
            continue
        cells = [s, us(get("astar")["avg_us"]), us(get("rsr")["avg_us"])]
        for key, _ in JUMPERS:
            r = get(key)
            cells.append("%s (%s)" % (us(r["avg_us"]), f(r["expanded"], 0)) if r else "")
        d = get("default")
        cells.append("**%s** (%s)" % (us(d["avg_us"]), f(d["expanded"], 0)))
        if peer:
            cells += [us(peer[(s, k)]) if (s, k) in peer else "" for k in ("jps2", "jps2+")]
        cells.append(ratio(float(get("jps")["avg_us"]) / float(d["avg_us"])))
        if peer:
            cells.append(ratio(float(d["avg_us"]) / peer[(s, "jps2+")]) if (s, "jps2+") in peer
                         else "")
        rows.append(cells)
    return table(header, rows)


def t_searches4(res):
    """The 4-connected candidates, every 100th row."""
    rows = []
    for s in MOVING_AI:
        d, a = res.row(s, 4, "default"), res.row(s, 4, "astar")
        if not d or not a:
            continue
        cells = [s, us(a["avg_us"])]
        for key in ("jps_pruned", "landmarks", "wavefront"):
            r = res.row(s, 4, key)
            cells.append(us(r["avg_us"]) if r else "")
        cells += ["**%s**" % us(d["avg_us"]), "%sx" % f(float(a["avg_us"]) / float(d["avg_us"]))]
        rows.append(cells)
    if not rows:
        return None
    return table(["set", "librsr A*", "JPS pruned", "JPS landmarks", "wavefront", "**default**",
                  "default / A*"], rows)


def t_preprocess(res):
    """rsr_preprocess per map (RSR_MAP_STAT_PREPROCESS_NS) and memory per cell, every map."""
    rows = []
    for s in MOVING_AI:
        cells = [s]
        for nb in ("4", "8"):
            m = [r for r in res.maps if r["set"] == s and r["nb"] == nb]
            cells.append(us(sum(float(r["prep_stat_ms"]) for r in m) / len(m)) if m else "")
        for nb in ("4", "8"):
            m = [r for r in res.maps if r["set"] == s and r["nb"] == nb]
            b = [float(r["memory_bytes"]) / (float(r["width"]) * float(r["height"])) for r in m]
            cells.append("%.2f / %.2f" % (sum(b) / len(b), max(b)) if b else "")
        if any(cells[1:]):
            rows.append(cells)
    if not rows:
        return None
    return table(["set", "preprocess ms, 4-conn", "8-conn", "B/cell mean / max, 4-conn",
                  "8-conn"], rows)


def span(xs, fmt="%.2f"):
    lo, hi = min(xs), max(xs)
    return fmt % lo if fmt % lo == fmt % hi else (fmt + "-" + fmt) % (lo, hi)


def t_updates_sets(res):
    """Per set: all its updates' median and p99, the default churned over fresh, maintenance."""
    rows = []
    for s in MOVING_AI:
        u = [r for r in res.updates if r["set"] == s]
        if not u:
            continue
        med = " / ".join("%.2f" % res.update_sets[(s, nb)][0] if (s, nb) in res.update_sets
                         else "" for nb in ("4", "8"))
        p99 = " / ".join("%.1f" % res.update_sets[(s, nb)][1] if (s, nb) in res.update_sets
                         else "" for nb in ("4", "8"))
        drift = [float(r["default_churned_us"]) / float(r["default_fresh_us"]) for r in u]
        rows.append([s, med + " us", p99, span(drift),
                     span([float(r["maintain_ms"]) for r in u], "%.1f") + " ms"])
    if not rows:
        return None
    return table(["set", "update median, 4 / 8-conn", "p99, 4 / 8", "default churned / fresh",
                  "rsr_map_maintain after the churn"], rows)


def t_scaling(res):
    if not res.scaling:
        return None
    dflt = "default_us" in res.scaling[0]
    rows = [[r["set"], r["map"], r["nb"], "x" + r["scale"], "%sx%s" % (r["width"], r["height"]),
             f(r["prep_ms"], 1), f(int(r["memory_bytes"]) / 2**20, 1),
             f(int(r["memory_bytes"]) / float(r["cells"]), 1), r["retained"], f(r["astar_us"]),
             f(r["rsr_us"]), f(r["speedup"], 2)] + ([f(r["default_us"])] if dflt else [])
            for r in res.scaling]
    return table(["set", "map", "nb", "scale", "size", "preproc ms", "memory MiB", "bytes/cell",
                  "retained", "A* us", "RSR us", "RSR speedup"] + (["default us"] if dflt else []),
                 rows)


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


def needs(rows, fn):
    """A table of the paper's comparison only when its run is in the results."""
    return lambda res: fn(res) if getattr(res, rows) else None


# The regenerate.sh command whose results each table reads.
SOURCE = {"SEARCHES8": "every20", "UPDATES": "updates", "SCALING": "scaling",
          "THREADS": "threads"}

TABLES = {"SEARCHES8": t_searches8, "SEARCHES4": needs("summary", t_searches4),
          "PREPROCESS": needs("maps", t_preprocess), "UPDATES": needs("updates", t_updates_sets),
          "SCALING": t_scaling,
          "THREADS": needs("threads", t_threads), "HEADLINE": needs("summary", t_headline),
          "TABLE1": needs("summary", t_table1), "TABLE2": needs("summary", t_table2),
          "VARIANTS": needs("summary", t_variants), "ASTAR": needs("summary", t_astar),
          "MACHINE": lambda res: "```\n" + res.machine + "\n```" if res.machine else None}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: report.py RESULTS_DIR PAGE_MD")
    res = Results(sys.argv[1])
    out, name, filled, kept = [], None, [], []
    for line in open(sys.argv[2]):
        key = line.strip()
        if name is None:
            out.append(line)
            if key.startswith("<!-- table ") and key.endswith(" -->"):
                name, held = key[len("<!-- table "):-len(" -->")], []
                if name not in TABLES:
                    sys.exit("report.py: unknown table " + name)
        elif key == "<!-- end %s -->" % name:
            text = TABLES[name](res)
            if text is None:
                out += held
                kept.append(name)
            else:
                if name != "MACHINE":
                    out.append(res.provenance(SOURCE.get(name, "paper")))
                out.append(text.rstrip("\n") + "\n")
                filled.append(name)
            out.append(line)
            name = None
        else:
            held.append(line)
    if name is not None:
        sys.exit("report.py: no <!-- end %s -->" % name)
    with open(sys.argv[2], "w") as page:
        page.write("".join(out))
    print("wrote %s: %s filled%s" % (sys.argv[2], ", ".join(filled) or "nothing",
                                    "; kept as they were: " + ", ".join(kept) if kept else ""))


if __name__ == "__main__":
    main()
