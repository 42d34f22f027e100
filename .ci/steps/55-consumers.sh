#!/usr/bin/env bash
# Every way a user consumes librsr (README, "Use from..."), on a build with
# both library kinds: pkg-config, CMake's find_package and a fully static
# link against the installed tree (suite 'install'), a meson subproject and
# pip (suite 'consumers'), and the C# binding under Mono. A skipped test
# (exit 77: a tool missing) fails the step: install-deps installs them all.
set -euo pipefail
cd "$(dirname "$0")/../.."

bash scripts/install-deps.sh
build=build-ci-consumers
if [ -f "$build/build.ninja" ]; then
    meson setup --reconfigure "$build" -Ddefault_library=both
else
    meson setup "$build" -Ddefault_library=both
fi
ninja -C "$build"
meson test -C "$build" --print-errorlogs --suite install --suite consumers --suite bindings
skipped=$(python3 -c '
import json, sys
for line in open(sys.argv[1]):
    t = json.loads(line)
    if t["result"] == "SKIP":
        print(t["name"])' "$build/meson-logs/testlog.json")
if [ -n "$skipped" ]; then
    echo "55-consumers: skipped, which CI does not accept: $skipped" >&2
    exit 1
fi
echo "55-consumers: ok"
