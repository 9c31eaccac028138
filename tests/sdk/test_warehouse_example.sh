#!/bin/sh
# examples/warehouse: validates, runs to completion (exit 0), and the same seed gives the same
# summary. usage: test_warehouse_example.sh DEMIR SOURCE_DIR WORK_DIR
set -eu
demir=$1 src=$2 work=$3
rm -rf "$work"
"$demir" validate "$src/examples/warehouse/config.yaml"
"$demir" run "$src/examples/warehouse/config.yaml" --out "$work/a" --quiet --deterministic-summary
"$demir" run "$src/examples/warehouse/config.yaml" --out "$work/b" --quiet --deterministic-summary
cmp "$work/a/summary.json" "$work/b/summary.json" || { echo "same seed, different summaries"; exit 1; }
echo "warehouse example: ok"
