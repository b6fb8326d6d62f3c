#!/usr/bin/env bash
# The main job: install missing packages, build incrementally, run the default stuntman scene.
# Usage: scripts/run.sh [SCENE] [stuntman run options...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
# ccache: share hits between clones of the repo (paths relative to the checkout).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake --preset dev >/dev/null
cmake --build --preset dev
scene="${1:-assets/scenes/default.yaml}"
shift || true
exec build/dev/bin/stuntman run "$scene" "$@"
