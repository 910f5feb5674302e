#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the main job (the default
# Brazilian disc, writing frames, curves, a summary and an animation to runs/brazilian).
#
#   bash scripts/quickstart.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bash scripts/build.sh "$build"
"$build/app/rockfrac" run scenarios/brazilian.toml --out runs/brazilian
