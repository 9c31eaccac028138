#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: lists the shipped plugins, validates
# the warm-up mission, runs it end to end with `demir run`, and draws its Gantt chart and paths.
# Outputs: runs/warmup/{summary.json,events.jsonl,trajectories.csv,gantt.png,trajectories.png}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build=${DEMIR_BUILD_DIR:-build}
config=${1:-configs/warmup.yaml}
out=runs/$(basename "$config" .yaml)
"$build/bin/demir" plugins
"$build/bin/demir" validate "$config"
"$build/bin/demir" run "$config" --out "$out"
# Debian's python3 carries matplotlib (installed by install-deps.sh).
/usr/bin/python3 scripts/plot_run.py "$out"
echo "summary: $out/summary.json"
