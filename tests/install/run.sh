#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Install and consume: `meson install` the build into a scratch DESTDIR,
# check the header, the soname link chain and rsr.pc are in place, then
# build every examples/*.c and tests/install/consumer.c against the
# installed tree with nothing but pkg-config, and run them with only the
# installed library on the loader path.
# Usage: run.sh SOURCE_ROOT BUILD_DIR PROJECT_VERSION
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) version=$3
. "$src/tests/install/install-tree.sh"
for h in rsr.h rsr-version.h; do
    [ -f "$root/include/$h" ] || fail "$h not installed in $root/include"
done
[ -f "$libdir/librsr.so.1.0.0" ] && [ ! -L "$libdir/librsr.so.1.0.0" ] ||
    fail "librsr.so.1.0.0 is not a real file in $libdir"
[ "$(readlink "$libdir/librsr.so.1")" = librsr.so.1.0.0 ] || fail "librsr.so.1 does not link to librsr.so.1.0.0"
[ "$(readlink "$libdir/librsr.so")" = librsr.so.1 ] || fail "librsr.so does not link to librsr.so.1"
echo "installed: $root/include/rsr.h, $libdir/librsr.so -> librsr.so.1 -> librsr.so.1.0.0, $pc"

# pkg-config sees the DESTDIR tree as a sysroot: its -I and -L point there.
export PKG_CONFIG_PATH=$(dirname "$pc") PKG_CONFIG_LIBDIR=$(dirname "$pc") PKG_CONFIG_SYSROOT_DIR=$dest
[ "$(pkg-config --modversion rsr)" = "$version" ] || fail "pkg-config says rsr $(pkg-config --modversion rsr), expected $version"
read -r -a flags <<<"$(pkg-config --cflags --libs rsr)"
case " ${flags[*]} " in *" -I$root/include "*) ;; *) fail "pkg-config --cflags gives ${flags[*]}" ;; esac

programs=("$src"/examples/*.c "$src/tests/install/consumer.c")
[ -e "${programs[0]}" ] || programs=("$src/tests/install/consumer.c")
map=$src/data/maps/arena2.map
for prog in "${programs[@]}"; do
    name=$(basename "$prog" .c)
    ${CC:-cc} -std=c99 -Wall -Wextra -Werror -o "$dest/$name" "$prog" "${flags[@]}"
    # The binary must load the installed library, not the build tree's.
    loaded=$(LD_LIBRARY_PATH=$libdir ldd "$dest/$name" | awk '$1 == "librsr.so.1" { print $3 }')
    [ "$loaded" = "$libdir/librsr.so.1" ] || fail "$name loads librsr from '$loaded'"
    echo "=== $name $map"
    (cd "$dest" && env LD_LIBRARY_PATH="$libdir" "./$name" "$map" | tail -n 5) ||
        fail "$name exited non-zero"
done
echo "ok: ${#programs[@]} programs built and run against the installed librsr $version"
