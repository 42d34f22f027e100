#!/usr/bin/env bash
# Regenerates doc/benchmarks.md and its plots from scratch: runs every
# benchmark of rsr-bench with the settings doc/benchmarks.md reports, then
# the plots and the report. Takes about 20 minutes on an idle 2-core
# machine, longer on a shared one.
# usage: bench/plot/regenerate.sh BUILD_DIR [RESULTS_DIR]
#   BUILD_DIR: a meson build of librsr (benchmarks want -Dbuildtype=release)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:?usage: bench/plot/regenerate.sh BUILD_DIR [RESULTS_DIR]}
results=${2:-$build/bench-results}
bench="$build/bench/rsr-bench"
mkdir -p "$results"

# The paper's comparison, sampled to fit a ~20-minute budget on 2 cores:
# Moving AI sets every 100th scenario row (a subset of the every-20th rows
# the Warthog figures of issue 2 use), mazes every 2nd map (one map per
# corridor width); the paper's sets 100 generated instances per map, the
# larger ones every Mth map (NAME/M).
sets=dao,bg512,rooms,random,mazes/2,adaptive-depth,bgmaps/2,rooms256/10
sets=$sets,adaptive-depth:x3,bgmaps:x3/6,rooms256:x3/30
commands=(
    "$bench --sets $sets --every 100 --out $results"
    "$bench --scaling --sets bg512,rooms,random --instances 10 --out $results"
    "$bench --updates --instances 1000 --out $results"
    "$bench --threads --out $results"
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
    for c in "${commands[@]}"; do echo "  ${c//$root\//}"; done
} >"$results/machine.txt"
for c in "${commands[@]}"; do
    name=$(echo "$c" | grep -oE -- "--(scaling|updates|threads)" | tr -d - || true)
    $c >"$results/${name:-paper}.txt" 2>"$results/${name:-paper}.err"
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$results/machine.txt"
"$here/all.sh" "$results" "$root/doc/images"
/usr/bin/python3 "$here/report.py" "$results" "$root/doc/benchmarks.md"
