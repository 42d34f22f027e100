#!/usr/bin/env bash
# Proves the benchmark runner works end to end: every mode of `rsr bench` in
# --quick form (each well under a minute), plus the plots and the report
# when matplotlib is there. No timing is asserted; a wrong answer (exit 1)
# fails the step.
set -euo pipefail
cd "$(dirname "$0")/../.."

data=${RSR_DATA:-../shared/data}
if [ ! -d "$data/movingai" ]; then
    echo "70-bench-quick: no benchmark data at $data: skipped"
    exit 0
fi
command -v meson >/dev/null && command -v ninja >/dev/null ||
    apt-get install -y meson ninja-build
# Reuse the build of the earlier steps (tools/test.sh makes build/).
[ -f build/build.ninja ] || meson setup build
ninja -C build tools/rsr

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
rsr=build/tools/rsr
"$rsr" scen data/scen/*.scen >/dev/null
"$rsr" bench --quick --data "$data" --out "$out"
"$rsr" bench --quick --scaling --data "$data" --out "$out"
"$rsr" bench --quick --updates --data "$data" --out "$out"
"$rsr" bench --quick --threads --data "$data" --out "$out"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
    tools/plot/all.sh "$out" "$out/plots"
    /usr/bin/python3 tools/plot/report.py "$out" "$out/benchmarks.md"
fi
echo "70-bench-quick: ok"
