#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the shipped plugins, then a real
# mission end to end with `demir run` (outputs in runs/warmup/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build=${DEMIR_BUILD_DIR:-build}
"$build/bin/demir" plugins
"$build/bin/demir" validate configs/warmup.yaml
