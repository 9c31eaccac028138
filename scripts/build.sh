#!/usr/bin/env bash
# Installs what is missing, then configures and builds demir into ./build (or $DEMIR_BUILD_DIR).
# Warnings are errors in CI (CI=true) and whenever DEMIR_WERROR=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build=${DEMIR_BUILD_DIR:-build}
werror=${DEMIR_WERROR:-OFF}
[[ "${CI:-}" == true ]] && werror=ON
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEMIR_WERROR="$werror"
cmake --build "$build" -j "${DEMIR_JOBS:-2}"
