#!/usr/bin/env bash
# Proves the benchmark program works end to end: every mode of rsr-bench
# (bench/) in --quick form (each well under a minute), plus the plots and the
# report when matplotlib is there. No timing is asserted; a wrong answer
# (exit 1) fails the step. The data folder is RSR_SHARED_DATA, else
# ../shared/data beside the source tree, as rsr-bench itself finds it.
set -euo pipefail
cd "$(dirname "$0")/../.."

data=${RSR_SHARED_DATA:-../shared/data}
if [ ! -d "$data/movingai" ]; then
    echo "70-bench-quick: no benchmark data at $data: skipped"
    exit 0
fi
command -v meson >/dev/null && command -v ninja >/dev/null ||
    apt-get install -y meson ninja-build
# Reuse the build of the earlier steps (scripts/test.sh makes build/).
[ -f build/build.ninja ] || meson setup build
ninja -C build tools/rsr bench/rsr-bench bench/rsr-bench-large

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bench=build/bench/rsr-bench
build/tools/rsr scen data/scen/*.scen >/dev/null
"$bench" --quick --data "$data" --out "$out"
"$bench" --quick --scaling --data "$data" --out "$out"
"$bench" --quick --updates --data "$data" --out "$out"
"$bench" --quick --threads --data "$data" --out "$out"
build/bench/rsr-bench-large data/maps/16room_000.map 2 200 20 # both settings must agree
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    bench/plot/all.sh "$out" "$out/plots"
    cp doc/benchmarks.md "$out/benchmarks.md" # the page is its own template
    /usr/bin/python3 bench/plot/report.py "$out" "$out/benchmarks.md"
fi
echo "70-bench-quick: ok"
