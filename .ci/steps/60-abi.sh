#!/usr/bin/env bash
# The ABI of librsr.so.1 against tests/abi/baseline.abi (tests/abi/README.md):
# additions pass, anything removed or changed fails. On a debug build, which
# the baseline was written from.
set -euo pipefail
cd "$(dirname "$0")/../.."

bash scripts/install-deps.sh
if ! dpkg-query -W -f='${Status}' abigail-tools 2>/dev/null | grep 'install ok installed' >/dev/null; then
    apt-get install -y --no-install-recommends abigail-tools ||
        { apt-get update && apt-get install -y --no-install-recommends abigail-tools; }
fi

build=build-ci-abi
if [ -f "$build/build.ninja" ]; then
    meson setup --reconfigure "$build" --buildtype=debug -Dtests=disabled
else
    meson setup "$build" --buildtype=debug -Dtests=disabled
fi
ninja -C "$build" lib/librsr.so.1.0.0
# Exit 77 (skip: no tools or no debug info) must not pass in CI.
rc=0
tests/abi/abi-check.sh "$build/lib/librsr.so.1" || rc=$?
if [ $rc -ne 0 ]; then
    echo "60-abi: abi-check.sh exit $rc" >&2
    exit 1
fi
echo "60-abi: ok"
