#!/usr/bin/env bash
# The main job: install missing packages, build incrementally, run the default stuntman scene.
# Usage: scripts/run.sh [SCENE] [stuntman run options...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev
scene="${1:-assets/scenes/default.yaml}"
shift || true
exec build/dev/bin/stuntman run "$scene" "$@"
