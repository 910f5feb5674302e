#!/usr/bin/env bash
# Install what is missing and build rockfrac (Release) in BUILD_DIR (default build/).
#
#   bash scripts/build.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
