#!/usr/bin/env bash
# The README's test command, exactly: configure, build, the whole meson test
# suite (unit, ABI, install-and-consume, examples, bindings).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/test.sh
