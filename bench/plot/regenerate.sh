#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Measures doc/benchmarks.md again: runs every rsr-bench benchmark the page
# reports, with its settings, then fills the page's tables in place
# (report.py) and draws its plots into doc/images/ (all.sh). About an hour
# on an idle 2-core machine; run it on an idle one, the figures are times.
#
# usage: bench/plot/regenerate.sh [BUILD_DIR [RESULTS_DIR]]
#   BUILD_DIR: a release build of librsr; default build-release, set up and
#   built here when missing (meson setup build-release -Dbuildtype=release).
#   RESULTS_DIR: where the CSVs and logs go; default BUILD_DIR/bench-results.
# Tables that rsr-bench does not make (a peer's harness, rsr-bench-large, the
# scratch drivers) keep what the page holds. A peer's figures on the same
# rows join the 8-connected table when RESULTS_DIR/warthog.csv exists
# (columns set,algorithm,mean_us; algorithm jps2 or jps2+).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-release}
results=${2:-$build/bench-results}
if ! /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    echo "regenerate.sh: the plots need matplotlib (apt-get install python3-matplotlib)" >&2
    exit 1
fi
if [ ! -x "$build/bench/rsr-bench" ]; then
    [ -d "$build" ] || meson setup "$build" "$root" -Dbuildtype=release
    ninja -C "$build" bench/rsr-bench
fi
bench="$build/bench/rsr-bench"
mkdir -p "$results/every20"

# NAME|COMMAND. Moving AI sets: every 20th scenario row 8-connected (the
# rows the peer's figures use), every 100th in both neighbourhoods for the
# paper's comparison and the 4-connected table; the paper's own sets 100
# seeded instances a map, the larger ones every Mth map (NAME/M).
paper=dao,bg512,rooms,random,mazes,adaptive-depth,bgmaps/2,rooms256/10
paper=$paper,adaptive-depth:x3,bgmaps:x3/6,rooms256:x3/30
commands=(
    "every20|$bench --8 --sets dao,bg512,rooms,random,mazes --out $results/every20"
    "paper|$bench --sets $paper --every 100 --out $results"
    "updates|$bench --updates --out $results"
    "scaling|$bench --scaling --sets bg512,rooms,random --instances 10 --out $results"
    "threads|$bench --threads --out $results"
)
{
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
    echo "build: buildtype=$(/usr/bin/python3 -c 'import json, sys
print([o["value"] for o in json.load(open(sys.argv[1])) if o["name"] == "buildtype"][0])' \
        "$build/meson-info/intro-buildoptions.json" 2>/dev/null || echo unknown)"
    echo "uname: $(uname -a)"
    echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
    lscpu | grep -E "^(Model name|CPU\(s\)|Thread|Core|Socket|L1d|L2|L3|Hypervisor)"
    echo "memory: $(grep MemTotal /proc/meminfo | tr -s ' ')"
    echo "commands:"
    for c in "${commands[@]}"; do n=${c%%|*} c=${c#*|}; echo "  $n: ${c//$root\//}"; done
} >"$results/machine.txt"
for c in "${commands[@]}"; do
    name=${c%%|*}
    ${c#*|} >"$results/$name.txt" 2>"$results/$name.err"
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$results/machine.txt"
"$here/all.sh" "$results" "$root/doc/images"
/usr/bin/python3 "$here/report.py" "$results" "$root/doc/benchmarks.md"
