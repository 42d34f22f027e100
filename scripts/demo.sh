#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A look at librsr on a shipped map (data/maps/arena2.map, Dragon Age:
# Origins, see data/README.md): a few long optimal paths, then every
# scenario of the map answered by A* and by RSR with their timings.
# Installs only the build tools (scripts/install-deps.sh demo) and builds
# an optimised rsr of its own (build-release/, --buildtype=release);
# RSR_BUILD_DIR picks another folder. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RSR_BUILD_DIR:-build-release}
map=data/maps/arena2.map
scen=data/scen/arena2.map.scen
repeat=20

bash scripts/install-deps.sh demo
if [ ! -f "$build/build.ninja" ]; then
    meson setup "$build" --buildtype=release >/dev/null
elif ! meson introspect "$build" --buildoptions | grep '"name": "buildtype", "value": "release"' >/dev/null; then
    meson configure "$build" -Dbuildtype=release >/dev/null
fi
echo "demo: building $build/tools/rsr (release)"
ninja -C "$build" tools/rsr | tail -n 1
rsr=$build/tools/rsr

echo
echo "== Long queries on $map (281x209): jump point search (plain, JPS+ with the run ends"
echo "   preprocessing builds, and JPS pruned by the rectangles' block tree), RSR and plain A*"
echo "   time_us: the median of $repeat warm runs of the query (rsr path --repeat $repeat),"
echo "   by the wall clock, after one untimed run that allocates the search's memory"
printf '%-26s %-10s %10s %7s %9s %9s\n' query algo cost cells expanded time_us
# The last (longest) scenario rows of the map: start and goal columns 5-8.
awk 'NF == 9' "$scen" | tail -n 4 | while read -r _ _ _ _ sx sy gx gy optimum; do
    for algo in JPS JPS+ JPS-pruned RSR A*; do
        flag=()
        [ "$algo" = "A*" ] && flag=(--astar)
        [ "$algo" = "JPS" ] && flag=(--jps)
        [ "$algo" = "JPS+" ] && flag=(--jps-plus)
        [ "$algo" = "JPS-pruned" ] && flag=(--jps-pruned)
        "$rsr" path "$map" "$sx" "$sy" "$gx" "$gy" --repeat "$repeat" "${flag[@]}" |
            awk -v q="($sx,$sy)->($gx,$gy)" -v a="$algo" '
            $1 == "cost" { c = $2 } $1 == "length" { l = $2 } $1 == "expanded" { e = $2 }
            $1 == "time_us" { t = $2 }
            END { printf "%-26s %-10s %10s %7s %9s %9s\n", q, a, c, l, e, t }'
    done
    echo "                           published optimum $optimum"
done

echo
echo "== Every scenario row of $scen: RSR"
echo "   avg_us and max_us: each row answered once, by the wall clock, one process"
echo "   for all rows (only the first row pays for allocating the search's memory)"
"$rsr" scen "$scen"
echo
echo "== The same rows: jump point search (no preprocessing)"
"$rsr" scen --jps "$scen"
echo
echo "== The same rows: JPS+ (jump point search with the run ends preprocessing builds)"
"$rsr" scen --jps-plus "$scen"
echo
echo "== The same rows: JPS pruned (JPS+ with no node in a rectangle off every shortest path)"
"$rsr" scen --jps-pruned "$scen"
echo
echo "== The same rows: plain A*"
"$rsr" scen --astar "$scen"
echo
echo "One path cell by cell: $rsr path $map SX SY GX GY   (add --4 for 4-connected moves)"
