#!/usr/bin/env bash
# The release tarball, as a distribution packager uses it: `meson dist`
# packs the committed tree (HEAD; it refuses uncommitted changes), then the
# tarball alone, unpacked outside the checkout, configures, builds and
# passes the whole test suite (tests needing ../shared skip there).
set -euo pipefail
cd "$(dirname "$0")/../.."

bash scripts/install-deps.sh
build=build-ci-dist
[ -f "$build/build.ninja" ] || meson setup "$build" -Dtests=disabled
# The tests run below, from the unpacked tarball, not from meson dist's
# own copy: that one would sit inside this checkout, beside ../shared.
meson dist -C "$build" --no-tests --formats xztar
tarball=$(ls "$build"/meson-dist/librsr-*.tar.xz)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar -C "$work" -xf "$tarball"
tree=$(echo "$work"/librsr-*)
if [ -e "$tree/.git" ] || find "$tree" -maxdepth 1 -name 'build*' | grep . >/dev/null; then
    echo "57-dist: $tarball holds a .git or build directory" >&2
    exit 1
fi
# Both library kinds, as distributions build them: install-static runs too.
meson setup "$tree/build" "$tree" -Ddefault_library=both
ninja -C "$tree/build"
meson test -C "$tree/build" --print-errorlogs
echo "57-dist: ok, $(basename "$tarball") ($(du -h "$tarball" | cut -f1)) builds and passes its tests"
