#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every ```c block of README.md is a whole program: each is compiled as C99
# with warnings as errors against the built librsr (the public header and
# the shared library only), run from the source root (the README's map
# paths are relative to it), and must exit 0 and print something.
#   run.sh SOURCE_ROOT BUILD_ROOT CC [CC ARGS...]
set -euo pipefail
src=$1 build=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One file per block: snippet-1.c, snippet-2.c, ...; prints the count.
count=$(awk -v dir="$work" '
    /^```c[[:space:]]*$/ { n++; file = sprintf("%s/snippet-%d.c", dir, n); inside = 1; next }
    /^```/ && inside { inside = 0; close(file); next }
    inside { print > file }
    END { print n + 0 }' "$src/README.md")
if [ "$count" -eq 0 ]; then
    echo "README.md has no \`\`\`c block: nothing to check"
    exit 1
fi

failed=0
for i in $(seq 1 "$count"); do
    c=$work/snippet-$i.c exe=$work/snippet-$i
    if ! "$@" -std=c99 -Wall -Wextra -Werror -pedantic-errors -I"$src/include" -I"$build" \
            "$c" -o "$exe" -L"$build/lib" -lrsr -Wl,-rpath,"$build/lib"; then
        echo "FAIL README C block $i does not compile:"
        cat -n "$c"
        failed=1
        continue
    fi
    rc=0
    out=$(cd "$src" && "$exe") || rc=$?
    if [ $rc -ne 0 ] || [ -z "$out" ]; then
        echo "FAIL README C block $i: exit $rc, output '${out}'"
        failed=1
    else
        echo "ok README C block $i: $out"
    fi
done
exit $failed
