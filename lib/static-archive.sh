#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# librsr.a with the same public face as librsr.so.1: one relocatable object,
# partially linked from the internals, in which every defined symbol but the
# rsr_* names of the version script is local. Hidden visibility alone would
# leave the C++ internals (and the std:: templates they instantiate) global
# in an archive, where they could clash with the program's own.
# --force-group-allocation turns COMDAT groups into plain sections first: a
# local symbol inside a group the final link may drop would dangle.
# Usage: static-archive.sh LIBRSR.sym CORE.a OUT.a LD OBJCOPY AR NM
set -euo pipefail
sym=$1 core=$2 out=$3 ld=$4 objcopy=$5 ar=$6 nm=$7
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The global: names of the version script, as check-exports.sh reads them.
sed -e 's|/\*.*\*/||' "$sym" | grep -oE '^[[:space:]]*[A-Za-z_][A-Za-z0-9_]*;' |
    tr -d ' \t;' | sort -u >"$work/keep"
"$ld" -r --force-group-allocation -o "$work/rsr.o" --whole-archive "$core" --no-whole-archive
"$objcopy" --keep-global-symbols="$work/keep" "$work/rsr.o"

# The archive must define exactly those names, nothing else globally.
"$nm" --defined-only --extern-only "$work/rsr.o" | awk 'NF == 3 { print $3 }' | sort -u >"$work/defined"
if ! diff -u --label "$sym" --label "$out (global definitions)" "$work/keep" "$work/defined"; then
    echo "static-archive.sh: the archive's global symbols differ from $sym" >&2
    exit 1
fi
rm -f "$out"
"$ar" rcs "$out" "$work/rsr.o"
