#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Static consumer: the installed librsr.a defines no global name but the
# rsr_* functions of lib/librsr.sym, `pkg-config --static` lists the C++
# runtime it needs, and consumer.c links into a fully static executable with
# nothing but those flags, then runs. Skips (77) when the build made no
# librsr.a (-Ddefault_library=shared).
# Usage: static.sh SOURCE_ROOT BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd)
. "$src/tests/install/install-tree.sh"
archive=$libdir/librsr.a
if [ ! -f "$archive" ]; then
    echo "SKIP: no librsr.a installed (configure with -Ddefault_library=both or static)"
    exit 77
fi

sed -e 's|/\*.*\*/||' "$src/lib/librsr.sym" | grep -oE '^[[:space:]]*[A-Za-z_][A-Za-z0-9_]*;' |
    tr -d ' \t;' | sort -u >"$dest/script"
nm --defined-only --extern-only "$archive" | awk 'NF == 3 { print $3 }' | sort -u >"$dest/defined"
diff -u --label lib/librsr.sym --label "$archive (global definitions)" "$dest/script" "$dest/defined" ||
    fail "librsr.a's global definitions differ from the version script"

export PKG_CONFIG_PATH=$(dirname "$pc") PKG_CONFIG_LIBDIR=$(dirname "$pc") PKG_CONFIG_SYSROOT_DIR=$dest
libs=$(pkg-config --static --libs rsr)
for need in -lrsr -lstdc++ -pthread; do
    case " $libs " in *" $need "*) ;; *) fail "pkg-config --static --libs rsr gives '$libs', without $need" ;; esac
done
read -r -a flags <<<"$(pkg-config --cflags rsr) $libs"
${CC:-cc} -std=c99 -Wall -Wextra -Werror -static -o "$dest/consumer" "$src/tests/install/consumer.c" "${flags[@]}" ||
    fail "static link with: ${flags[*]}"
if readelf -d "$dest/consumer" | grep NEEDED >/dev/null; then
    readelf -d "$dest/consumer" | grep NEEDED
    fail "the static consumer still needs shared libraries"
fi
"$dest/consumer" || fail "static consumer exited non-zero"
echo "ok: librsr.a exports $(wc -l <"$dest/defined") rsr_* names only; static consumer linked with '$libs' and ran"
