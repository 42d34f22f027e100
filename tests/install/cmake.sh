#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CMake consumer: `meson install` into a scratch DESTDIR, then a CMake
# project (tests/install/cmake/) finds it with find_package(rsr 0.1
# REQUIRED), links rsr::rsr (and rsr::rsr_static when librsr.a is there),
# builds and runs consumer.c. Also: a request for another major version is
# refused. Skips (77) without cmake.
# Usage: cmake.sh SOURCE_ROOT BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd)
if ! command -v cmake >/dev/null; then
    echo "SKIP: cmake not installed (apt-get install cmake)"
    exit 77
fi
. "$src/tests/install/install-tree.sh"
config=$libdir/cmake/rsr/rsrConfig.cmake
[ -f "$config" ] && [ -f "$libdir/cmake/rsr/rsrConfigVersion.cmake" ] ||
    fail "rsrConfig.cmake or rsrConfigVersion.cmake not installed in $libdir/cmake/rsr"

# The installed tree is found through CMAKE_PREFIX_PATH alone, as a user
# with a custom prefix would.
cmake -S "$src/tests/install/cmake" -B "$dest/cmake-build" -G Ninja \
    -DCMAKE_PREFIX_PATH="$root" -DRSR_CONSUMER="$src/tests/install/consumer.c" \
    >"$dest/cmake.log" 2>&1 || { cat "$dest/cmake.log"; fail "cmake configure"; }
cmake --build "$dest/cmake-build" >"$dest/build.log" 2>&1 ||
    { cat "$dest/build.log"; fail "cmake --build"; }

# The binary must load the installed library by its RPATH alone (meson
# test puts the build tree on LD_LIBRARY_PATH).
unset LD_LIBRARY_PATH
loaded=$(ldd "$dest/cmake-build/consumer" | awk '$1 == "librsr.so.1" { print $3 }')
[ "$loaded" = "$libdir/librsr.so.1" ] || fail "consumer loads librsr from '$loaded'"
"$dest/cmake-build/consumer" || fail "consumer (rsr::rsr) exited non-zero"
if [ -f "$libdir/librsr.a" ]; then
    [ -x "$dest/cmake-build/consumer-static" ] || fail "rsr::rsr_static missing though librsr.a is installed"
    if ldd "$dest/cmake-build/consumer-static" | grep librsr >/dev/null; then
        fail "consumer-static still loads librsr.so"
    fi
    "$dest/cmake-build/consumer-static" || fail "consumer-static (rsr::rsr_static) exited non-zero"
fi

# Major version 1 is not 0.x: find_package must refuse it.
mkdir -p "$dest/v1"
cat >"$dest/v1/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.13)
project(rsr_wrong_version C)
find_package(rsr 1.0 REQUIRED)
CMAKE
if cmake -S "$dest/v1" -B "$dest/v1/build" -DCMAKE_PREFIX_PATH="$root" >"$dest/v1.log" 2>&1; then
    cat "$dest/v1.log"
    fail "find_package(rsr 1.0) accepted version $(sed -n 's/set(PACKAGE_VERSION "\(.*\)")/\1/p' "$libdir/cmake/rsr/rsrConfigVersion.cmake")"
fi
grep -q 'with requested version "1.0"' "$dest/v1.log" || { cat "$dest/v1.log"; fail "find_package(rsr 1.0) failed for another reason"; }
echo "ok: find_package(rsr 0.1) found $config; rsr::rsr$([ -f "$libdir/librsr.a" ] && echo ' and rsr::rsr_static') built and ran; rsr 1.0 refused"
