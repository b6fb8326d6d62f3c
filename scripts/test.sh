#!/usr/bin/env bash
# The whole test suite: install missing packages, configure, build incrementally, run ctest.
# Usage: scripts/test.sh [PRESET]   (PRESET: ci — warnings are errors — by default; dev; asan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-ci}"
scripts/deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
