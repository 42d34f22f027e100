#!/usr/bin/env bash
# Sanitizers. 1: the whole meson test suite on a GCC build with
# AddressSanitizer + UndefinedBehaviorSanitizer, the randomised work scaled
# down (RSR_TEST_SCALE, default 0.1 here). 2: the concurrency test on a clang
# ThreadSanitizer build. Any sanitizer report stops the program and fails
# the step.
set -euo pipefail
cd "$(dirname "$0")/../.."

bash scripts/install-deps.sh
missing=()
for p in clang libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep 'install ok installed' >/dev/null || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    apt-get install -y --no-install-recommends "${missing[@]}" ||
        { apt-get update && apt-get install -y --no-install-recommends "${missing[@]}"; }
fi

# Configures (or reconfigures) a build directory; the rest are meson options.
setup() {
    local dir=$1
    shift
    if [ -f "$dir/build.ninja" ]; then
        meson setup --reconfigure "$dir" "$@"
    else
        meson setup "$dir" "$@"
    fi
}

export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
export RSR_TEST_SCALE=${RSR_TEST_SCALE:-0.1}

# GCC links its sanitizer runtimes as shared libraries, so librsr.so links
# with them. b_lundef=false because the runtime's symbols resolve at load
# time. Left out: the abi suite (it checks the shipped library's imports,
# which a sanitizer adds to), and the bindings and install suites (they load
# the library into python, luajit, lua and consumers built without the
# sanitizer, where the ASan runtime cannot come first; the README's C
# snippets, compiled by tests/readme, are such consumers too).
echo "--- address,undefined (gcc), RSR_TEST_SCALE=$RSR_TEST_SCALE"
CC=gcc CXX=g++ setup build-ci-asan -Db_sanitize=address,undefined -Db_lundef=false \
    --buildtype=debugoptimized
ninja -C build-ci-asan
# A failure here still lets the TSan run below report; the step fails at the end.
failed=0
meson test -C build-ci-asan --print-errorlogs --no-suite abi --no-suite bindings --no-suite consumers \
    --no-suite install --no-suite readme || failed=1

# clang's sanitizer runtimes are static, so librsr.so cannot link here (it
# passes -Wl,--no-undefined); the concurrency test links the static
# internals and is built alone.
echo "--- thread (clang)"
CC=clang CXX=clang++ setup build-ci-tsan -Db_sanitize=thread -Db_lundef=false \
    --buildtype=debugoptimized
ninja -C build-ci-tsan tests/robust/test-threads
RSR_TEST_SCALE=1 meson test -C build-ci-tsan --no-rebuild --print-errorlogs threads || failed=1
if [ $failed -ne 0 ]; then
    echo "40-sanitizers: FAILED (see the test logs above)" >&2
    exit 1
fi
echo "40-sanitizers: ok"
