#!/usr/bin/env bash
# The whole test suite: install missing packages, configure, build incrementally, run ctest.
# Usage: scripts/test.sh [PRESET]   (PRESET: ci — warnings are errors — by default; dev; asan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-ci}"
scripts/deps.sh
# ccache: share hits between clones of the repo (paths relative to the checkout).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
