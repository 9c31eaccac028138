#!/usr/bin/env bash
# validate equals run: on every config of tests/config/data/bad_params (plugin parameters a plugin
# refuses, tasks their world cannot host), `demir validate` and `demir run` both exit 2, without
# a signal, and print the same FILE:LINE:COLUMN error lines.
# Usage: test_validate_equals_run.sh DEMIR_BINARY PLUGIN_DIR SOURCE_DIR WORK_DIR
set -u
demir=$1 plugins=$2 src=$3 work=$4
export DEMIR_PLUGIN_PATH=$plugins
mkdir -p "$work"
failures=0 passed=0
errors() { grep -E '^[^ ]+:[0-9]+:[0-9]+: ' <<<"$1"; }
for config in "$src"/tests/config/data/bad_params/*.yaml; do
  name=$(basename "$config" .yaml)
  v_out=$(timeout 60 "$demir" validate "$config" 2>&1); v=$?
  r_out=$(timeout 60 "$demir" run --quiet --out "$work/$name" "$config" 2>&1); r=$?
  v_err=$(errors "$v_out") r_err=$(errors "$r_out")
  if [[ $v != 2 || $r != 2 ]]; then
    echo "FAIL: $name: validate exited $v, run exited $r (expected 2 and 2)"; echo "$v_out" "$r_out" | head -10
    failures=$((failures + 1)); continue
  fi
  if [[ -z $v_err || "$v_err" != "$r_err" ]]; then
    echo "FAIL: $name: validate and run refuse differently"; echo "validate: $v_err"; echo "run:      $r_err"
    failures=$((failures + 1)); continue
  fi
  echo "ok: $name: $v_err"
  passed=$((passed + 1))
done
echo "$passed passed, $failures failed"
[[ $passed -gt 0 && $failures == 0 ]]
