#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The soname is librsr.so.1 for the life of this ABI (see meson.build), and
# the build tree has the usual link chain librsr.so -> librsr.so.1 -> real file.
# Usage: check-soname.sh PATH/TO/librsr.so
set -euo pipefail
lib=$1
dir=$(dirname "$lib")
status=0
soname=$(readelf -d "$lib" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
if [ "$soname" != "librsr.so.1" ]; then
    echo "FAIL: soname is '$soname', expected librsr.so.1"
    status=1
fi
for f in librsr.so librsr.so.1; do
    if [ ! -L "$dir/$f" ]; then
        echo "FAIL: $dir/$f is not a symbolic link"
        status=1
    fi
done
real=$(readlink -f "$dir/librsr.so")
case "$(basename "$real")" in
librsr.so.1.*) ;;
*) echo "FAIL: librsr.so resolves to $real, expected librsr.so.1.*"; status=1 ;;
esac
[ "$status" = 0 ] && echo "ok: soname $soname, $(basename "$real")"
exit "$status"
