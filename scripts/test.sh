#!/usr/bin/env bash
# The README's second command: install what is missing, build, run the default test suite
# (everything but the paper-resolution runs labelled `long`).
#
#   bash scripts/test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bash scripts/build.sh "$build"
ctest --test-dir "$build" -LE long --output-on-failure -j"$(nproc)"
