#!/usr/bin/env bash
# Warnings are errors: the whole tree (library, tools, benchmarks, examples,
# fuzz targets, tests) built with -Dwerror=true at the project's warning
# level, once with gcc and once with clang. Nothing is run here; step 20
# runs the tests.
set -euo pipefail
cd "$(dirname "$0")/../.."

bash scripts/install-deps.sh
for cc in gcc clang; do
    cxx=g++
    [ "$cc" = clang ] && cxx=clang++
    build=build-ci-werror-$cc
    echo "--- $cc, -Dwerror=true"
    if [ -f "$build/build.ninja" ]; then
        CC=$cc CXX=$cxx meson setup --reconfigure "$build" -Dwerror=true
    else
        CC=$cc CXX=$cxx meson setup "$build" -Dwerror=true
    fi
    ninja -C "$build"
done
echo "30-werror: ok"
