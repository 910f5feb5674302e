#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job.
#
#   bash scripts/quickstart.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
"$build/app/rockfrac" run scenarios/brazilian.toml --out runs/brazilian
