#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# rsr.h compiles on its own, twice included, as strict C99 or C++11 with
# every warning an error, under the given compiler.
# Usage: check-header.sh COMPILER c|c++ INCLUDE_DIR BUILD_DIR
set -euo pipefail
compiler=$1 lang=$2 incdir=$3 builddir=$4
if ! command -v "$compiler" >/dev/null; then
    echo "SKIP: $compiler not installed"
    exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ "$lang" = c ]; then
    src=$tmp/use.c
    flags=(-std=c99 -pedantic -Werror -Wall -Wextra -Wstrict-prototypes -Wmissing-prototypes -Wshadow)
else
    src=$tmp/use.cpp
    flags=(-std=c++11 -pedantic -Werror -Wall -Wextra -Wshadow -Wold-style-cast)
fi
# rsr.h first, so it cannot lean on anything included before it.
cat >"$src" <<'SRC'
#include "rsr.h"
#include "rsr.h"

int use(const char *text);
int use(const char *text) {
    rsr_map *map = 0;
    rsr_point p = {1, 2};
    rsr_query q = {0, 0, 1, 1};
    rsr_status st = rsr_map_parse(text, 0, RSR_NEIGHBORHOOD_8, &map);
    rsr_map_destroy(map);
    return (st == RSR_OK) + p.x + q.gx + (RSR_VERSION_NUMBER > 0) + (RSR_MAX_SIDE > 0);
}
SRC
"$compiler" "${flags[@]}" -I "$incdir" -I "$builddir" -c "$src" -o "$tmp/use.o"
echo "ok: $compiler ${flags[*]}"
