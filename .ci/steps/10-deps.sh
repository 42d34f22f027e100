#!/usr/bin/env bash
# Everything the build and the test suite need (apt-get, only what is missing).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/install-deps.sh
