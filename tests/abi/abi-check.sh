#!/usr/bin/env bash
# Compares the ABI of a built librsr.so.1 with tests/abi/baseline.abi.
#
#   abi-check.sh LIBRARY            check (meson test suite 'abi', CI step 60)
#   abi-check.sh LIBRARY --update   rewrite the baseline (see README.md)
#
# Passes when the ABI is identical or only grew (added functions or
# variables); fails on anything removed or changed. abidiff's exit status
# is a bit set: 1 error, 2 usage error, 4 ABI change, 8 incompatible
# change. A type change (say, a field added to rsr_point) is only bit 4, so
# bit 4 alone is judged by the report's summary: it passes only when
# nothing was removed or changed. Needs abidw/abidiff (abigail-tools) and a
# library built with debug info; exits 77 (skip) without them.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
baseline=$here/baseline.abi

if [ $# -lt 1 ] || [ $# -gt 2 ] || { [ $# -eq 2 ] && [ "$2" != --update ]; }; then
    echo "usage: $0 LIBRARY [--update]" >&2
    exit 2
fi
lib=$1

for tool in abidw abidiff readelf; do
    if ! command -v "$tool" >/dev/null; then
        echo "$tool not found (apt-get install abigail-tools binutils): skipping"
        exit 77
    fi
done
if ! readelf -S "$lib" | grep '\.debug_info' >/dev/null; then
    echo "$lib has no debug info (build with -g, e.g. --buildtype=debug): skipping"
    exit 77
fi

# Only what rsr.h declares, without paths, line numbers, DT_NEEDED entries
# (sanitizer builds add some) or sequence type ids (which shift when a
# function is added): the baseline then changes only when the ABI does.
abidw_flags=(--no-corpus-path --no-comp-dir-path --no-show-locs --no-elf-needed
             --type-id-style hash --headers-dir "$root/include" --drop-private-types
             --exported-interfaces-only)

if [ $# -eq 2 ]; then
    abidw "${abidw_flags[@]}" --out-file "$baseline" "$lib"
    echo "wrote $baseline from $lib"
    exit 0
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
abidw "${abidw_flags[@]}" --out-file "$tmp/current.abi" "$lib"
rc=0
abidiff "$baseline" "$tmp/current.abi" >"$tmp/report" 2>&1 || rc=$?
cat "$tmp/report"

if [ $rc -eq 0 ]; then
    echo "ABI matches $baseline"
    exit 0
fi
if [ $((rc & 3)) -ne 0 ]; then
    echo "abidiff failed (exit $rc)" >&2
    exit 1
fi
if [ $((rc & 8)) -ne 0 ]; then
    echo "INCOMPATIBLE ABI change against $baseline (abidiff exit $rc)" >&2
    exit 1
fi
# Bit 4 only: compatible if every summary line removes and changes nothing.
if grep -E 'changes summary: ' "$tmp/report" | grep -vE ': 0 Removed(,| )' >/dev/null; then
    echo "ABI change removes symbols against $baseline (abidiff exit $rc)" >&2
    exit 1
fi
if grep -E 'changes summary: ' "$tmp/report" | grep -E ' Changed' | grep -vE ', 0 Changed' >/dev/null; then
    echo "ABI change alters existing functions or variables against $baseline (abidiff exit $rc)" >&2
    exit 1
fi
echo "ABI only grew against $baseline (abidiff exit $rc): compatible"
