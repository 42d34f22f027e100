#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A look at librsr on a shipped map (data/maps/arena2.map, Dragon Age:
# Origins, see data/README.md): a few long optimal paths, then every
# scenario of the map answered by A* and by RSR with their timings.
# RSR_BUILD_DIR picks the build directory (default: build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RSR_BUILD_DIR:-build}
map=data/maps/arena2.map
scen=data/scen/arena2.map.scen

bash tools/install-deps.sh
[ -f "$build/build.ninja" ] || meson setup "$build"
ninja -C "$build"
rsr=$build/tools/rsr
if [ ! -x "$rsr" ]; then
    echo "demo: $rsr was not built (the command-line tool, tools/rsr.cpp, is not in this tree yet)"
    exit 1
fi

echo "== Long queries on $map (281x209), RSR against plain A*"
printf '%-26s %-6s %10s %7s %9s %9s\n' query algo cost cells expanded time_us
# The last (longest) scenario rows of the map: start and goal columns 5-8.
awk 'NF == 9' "$scen" | tail -n 4 | while read -r _ _ _ _ sx sy gx gy optimum; do
    for algo in RSR A*; do
        flag=()
        [ "$algo" = "A*" ] && flag=(--astar)
        "$rsr" path "$map" "$sx" "$sy" "$gx" "$gy" "${flag[@]}" | awk -v q="($sx,$sy)->($gx,$gy)" -v a="$algo" '
            $1 == "cost" { c = $2 } $1 == "length" { l = $2 } $1 == "expanded" { e = $2 }
            $1 == "time_us" { t = $2 }
            END { printf "%-26s %-6s %10s %7s %9s %9s\n", q, a, c, l, e, t }'
    done
    echo "                           published optimum $optimum"
done

echo
echo "== Every scenario row of $scen: RSR"
"$rsr" scen "$scen"
echo
echo "== The same rows: plain A*"
"$rsr" scen --astar "$scen"
echo
echo "One path cell by cell: $rsr path $map SX SY GX GY   (add --4 for 4-connected moves)"
