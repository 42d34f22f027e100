#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The exported ABI of librsr.so is exactly what lib/librsr.sym lists, which
# is exactly what include/rsr.h declares, all of it rsr_-prefixed, C only,
# in its version nodes (LIBRSR_0.1, then one per release); and what the library imports comes from the C and C++
# runtimes it names, nothing else.
# Usage: check-exports.sh LIBRSR.so LIBRSR.sym RSR.h BUILD_DIR
set -euo pipefail
lib=$1 sym=$2 header=$3 builddir=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }

# Defined dynamic symbols, without the version node's own absolute symbol.
nm -D --defined-only "$lib" | awk '$2 != "A" { sub(/@.*/, "", $3); print $3 }' | sort -u >"$tmp/exported"
# Names in the version script's global: sections.
sed -e 's|/\*.*\*/||' "$sym" | grep -oE '^[[:space:]]*[A-Za-z_][A-Za-z0-9_]*;' |
    tr -d ' \t;' | sort -u >"$tmp/script"
# Functions the header declares: preprocess it (no comments left) and take
# every rsr_ name called like a function.
${CC:-cc} -E -P -I "$(dirname "$header")" -I "$builddir" "$header" |
    grep -oE '\brsr_[a-z0-9_]+[[:space:]]*\(' | tr -d ' \t(' | sort -u >"$tmp/header"

[ -s "$tmp/exported" ] || fail "no symbols exported from $lib"
[ -s "$tmp/header" ] || fail "no functions found in $header"

if ! diff -u --label "$sym" --label "$lib (exported)" "$tmp/script" "$tmp/exported"; then
    fail "exported symbols differ from the version script"
fi
if ! diff -u --label "$header (declared)" --label "$sym" "$tmp/header" "$tmp/script"; then
    fail "the version script differs from the functions of the header"
fi
if grep -v '^rsr_' "$tmp/exported"; then fail "exported symbols above lack the rsr_ prefix"; fi
if grep '^_Z' "$tmp/exported"; then fail "C++ symbols above leak out of the library"; fi

# Every export is a function of a version node the script defines.
objdump -T "$lib" | awk '$NF ~ /^rsr_/' >"$tmp/table"
nodes=$(sed -e 's|/\*.*\*/||' "$sym" | grep -oE '^LIBRSR_[0-9.]+' | sort -u | tr '\n' ' ')
if awk -v nodes=" $nodes" '$3 != "DF" || index(nodes, " " $(NF-1) " ") == 0' "$tmp/table" | grep .; then
    fail "exports above are not functions of a version node of $sym ($nodes)"
fi

# Imports: only from the runtimes the library is linked against, and every
# one of them resolvable. A static iostream initialiser would be a surprise.
allowed='^(libstdc\+\+\.so\.6|libgcc_s\.so\.1|libc\.so\.6|libm\.so\.6|ld-linux[-a-z0-9_.]*\.so\.2|libpthread\.so\.0)$'
readelf -d "$lib" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p' >"$tmp/needed"
if grep -vE "$allowed" "$tmp/needed"; then fail "unexpected libraries above in NEEDED"; fi
nm -D --undefined-only "$lib" | awk '$1 == "U" { print $2 }' >"$tmp/imports"
if grep -vE '@(GLIBC|GLIBCXX|CXXABI|GCC)_[0-9.]+$' "$tmp/imports"; then
    fail "imports above come from no known runtime version"
fi
if grep -E '_ZNSt8ios_base4Init' "$tmp/imports"; then
    fail "the library runs a static iostream initialiser"
fi
if ldd -r "$lib" 2>&1 | grep -i 'undefined symbol'; then fail "unresolved symbols above"; fi

count=$(wc -l <"$tmp/exported")
[ "$status" = 0 ] && echo "ok: $count symbols, all rsr_, all in $nodes, header == script == library"
exit "$status"
