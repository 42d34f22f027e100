#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The full test suite, as CI runs it: dependencies, configure (or
# reconfigure) the build directory, build, `meson test`. Safe to run again;
# exits non-zero when anything fails. RSR_BUILD_DIR picks another build
# directory (default: build); extra arguments go to `meson test`.
# --quick (first argument): the quick tier instead, `meson test --suite
# quick`, about a minute on two cores (tests/meson.build says what is in it).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RSR_BUILD_DIR:-build}
suite=()
if [ "${1:-}" = "--quick" ]; then
    suite=(--suite quick)
    shift
fi

bash scripts/install-deps.sh
if [ -f "$build/build.ninja" ]; then
    meson setup --reconfigure "$build"
else
    meson setup "$build"
fi
ninja -C "$build"
meson test -C "$build" --print-errorlogs "${suite[@]}" "$@"
