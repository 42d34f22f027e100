#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Meson subproject consumer: a tiny project (tests/consumers/subproject/)
# with this source tree linked in as subprojects/librsr gets librsr from
# dependency('rsr', fallback : ['librsr', 'rsr_dep']), builds consumer.c
# and runs it: once with the shared library, once with
# -Ddefault_library=static (then the executable must not need librsr.so).
# No network, no wrap download.
# Usage: subproject.sh SOURCE_ROOT
set -euo pipefail
src=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

proj=$work/consumer
mkdir -p "$proj/subprojects"
cp "$src/tests/consumers/subproject/meson.build" "$src/tests/install/consumer.c" "$proj/"
ln -s "$src" "$proj/subprojects/librsr"
# meson test puts the parent build's library on LD_LIBRARY_PATH; the
# consumer must find its own.
unset LD_LIBRARY_PATH

for mode in shared static; do
    out=$work/build-$mode
    # --wrap-mode=nodownload: the fallback must come from subprojects/ as it is.
    # --buildtype=plain: no optimiser, the quickest build of the library.
    meson setup "$out" "$proj" --wrap-mode=nodownload --force-fallback-for=rsr \
        --buildtype=plain -Ddefault_library="$mode" >"$work/setup.log" 2>&1 ||
        { cat "$work/setup.log"; fail "meson setup ($mode)"; }
    ninja -C "$out" -j2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "ninja ($mode)"; }
    if [ "$mode" = shared ]; then
        ldd "$out/consumer" | grep "$out/subprojects/librsr/lib/librsr.so.1" >/dev/null ||
            { ldd "$out/consumer"; fail "the shared consumer does not load the subproject's librsr.so.1"; }
    elif readelf -d "$out/consumer" | grep 'librsr\.so' >/dev/null; then
        fail "the static consumer still needs librsr.so"
    fi
    "$out/consumer" || fail "consumer ($mode) exited non-zero"
done
echo "ok: dependency('rsr', fallback : ['librsr', 'rsr_dep']) built and ran, shared and static"
