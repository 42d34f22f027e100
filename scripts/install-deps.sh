#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs, with apt-get, whatever is needed and not yet installed:
#   install-deps.sh        the build and the whole test suite (all)
#   install-deps.sh demo   only what scripts/demo.sh needs: the build tools
# Idempotent: with everything present it changes nothing and needs no
# network. As root it runs apt-get itself; otherwise through sudo when sudo
# is there.
set -euo pipefail

# meson needs python3, which it depends on; ld, objcopy, ar and nm come
# from binutils (lib/meson.build). Everything else is optional to the build.
demo=(meson ninja-build gcc g++ binutils)
case "${1:-all}" in
demo)
    packages=("${demo[@]}")
    ;;
all)
    packages=(
        meson ninja-build pkg-config gcc g++ clang binutils # build, ABI tests
        check valgrind                                      # unit tests, valgrind setup
        python3 python3-pytest python3-numpy luajit         # binding tests
        doxygen libpng-dev                                  # doc test, rsr render --png
        cmake python3-mesonpy python3-venv mono-mcs mono-runtime # consumer tests: CMake, pip, C#
    )
    ;;
*)
    echo "usage: install-deps.sh [all|demo]" >&2
    exit 2
    ;;
esac

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep 'install ok installed' >/dev/null || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: everything is installed"
    exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
    as_root=()
elif command -v sudo >/dev/null; then
    as_root=(sudo)
else
    echo "install-deps: missing ${missing[*]}; run as root or install sudo" >&2
    exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# A fresh container has no package lists yet.
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}" ||
    { "${as_root[@]}" apt-get update && "${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; }
