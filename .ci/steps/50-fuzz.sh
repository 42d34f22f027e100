#!/usr/bin/env bash
# Bounded fuzzing: both libFuzzer targets (fuzz/) built with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer, each run for a fixed
# number of inputs starting from the seed corpus (a couple of minutes in
# all). A crash, a failed check, a leak or a sanitizer report fails the step;
# libFuzzer then leaves the input in build-ci-fuzz/artifacts/ and prints it.
# RSR_FUZZ_SCALE multiplies the run counts.
set -euo pipefail
cd "$(dirname "$0")/../.."

bash scripts/install-deps.sh
missing=()
for p in clang libclang-rt-14-dev libfuzzer-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep 'install ok installed' >/dev/null || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    apt-get install -y --no-install-recommends "${missing[@]}" ||
        { apt-get update && apt-get install -y --no-install-recommends "${missing[@]}"; }
fi

build=build-ci-fuzz
# The library is instrumented for coverage too (fuzzer-no-link); only the
# fuzz targets are built, as clang cannot link librsr.so with a sanitizer.
opts=(-Dfuzzing=true -Db_sanitize=address,undefined -Db_lundef=false -Dtests=disabled
      -Dc_args=-fsanitize=fuzzer-no-link -Dcpp_args=-fsanitize=fuzzer-no-link)
if [ -f "$build/build.ninja" ]; then
    CC=clang CXX=clang++ meson setup --reconfigure "$build" "${opts[@]}"
else
    CC=clang CXX=clang++ meson setup "$build" "${opts[@]}"
fi
ninja -C "$build" fuzz/fuzz-parse fuzz/fuzz-api

export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
scale=${RSR_FUZZ_SCALE:-1}
mkdir -p "$build/artifacts"

# fuzz TARGET RUNS: new inputs go to a scratch directory, never into the
# repository's corpus; max_total_time caps a slow machine.
fuzz() {
    local target=$1 runs=$(( $2 * scale )) work
    work=$(mktemp -d)
    echo "--- fuzz-$target: $runs inputs"
    "$build/fuzz/fuzz-$target" -runs="$runs" -max_total_time=$(( 90 * scale )) -max_len=4096 \
        -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$build/artifacts/$target-" "$work" "fuzz/corpus/$target"
    rm -rf "$work"
}
fuzz parse 1000000
fuzz api 20000
echo "50-fuzz: ok"
