#!/bin/sh
# Regenerates the pictures of the README and the API reference with
# `rsr render`. Run from the source root: doc/images/render.sh BUILD_DIR
# SPDX-License-Identifier: MIT
set -eu
rsr="${1:-build}/tools/rsr"
"$rsr" render data/maps/den101d.map --path 10 26 60 20 --out doc/images/den101d-path.png
"$rsr" render data/maps/16room_000.map --path 5 5 500 500 --out doc/images/16room_000-path.png
