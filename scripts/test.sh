#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit, contract, scenario).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build=${DEMIR_BUILD_DIR:-build}
ctest --test-dir "$build" --output-on-failure -j "${DEMIR_JOBS:-2}" --timeout 600
