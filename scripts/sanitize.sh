#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer + LeakSanitizer (the
# `sanitize` CMake preset, into build-sanitize/) and runs the whole test suite under them; any
# finding fails its test. The SPIN model check is left out: it runs SPIN's own C, not ours.
# See docs/fuzzing.md, "Sanitizers".   DEMIR_JOBS (default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Warnings are the normal build's job (-Werror there in CI): GCC warns falsely under ASan
# (-Wmaybe-uninitialized inside std::function and std::regex, as its manual says it may).
cmake --preset sanitize -DDEMIR_WERROR=OFF
cmake --build --preset sanitize -j "${DEMIR_JOBS:-2}"
ctest --preset sanitize -j "${DEMIR_JOBS:-2}" --timeout 900
