#!/usr/bin/env bash
# The demir command as a user meets it: output and exit status (0 ok, 2 bad input, 1 failure).
# Usage: test_cli.sh DEMIR_BINARY PLUGIN_DIR SOURCE_DIR
set -u
demir=$1 plugins=$2 src=$3
export DEMIR_PLUGIN_PATH=$plugins
failures=0 passed=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# expect STATUS PATTERN -- COMMAND...: runs COMMAND, checks its exit status and that its
# combined output matches the extended regular expression PATTERN.
expect() {
  local want=$1 pattern=$2; shift 3
  local out status
  out=$("$@" 2>&1); status=$?
  if [[ $status != "$want" ]]; then
    echo "FAIL: '$*' exited $status, expected $want"; echo "$out" | head -20; failures=$((failures + 1)); return
  fi
  if ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL: '$*' output lacks /$pattern/"; echo "$out" | head -20; failures=$((failures + 1)); return
  fi
  passed=$((passed + 1))
}

expect 0 "Subcommands:" -- "$demir" --help
expect 0 "describe" -- "$demir" plugins --help
expect 0 "^gpr +tie_break_rule +1\.0\.0" -- "$demir" plugins
expect 0 "^time-to-transport +cost_function +1\.0\.0" -- "$demir" plugins
# The columns line up whatever an id's length: every row's kind and version start where the
# header's KIND and VERSION do.
if "$demir" plugins 2>/dev/null | awk 'NR == 1 { k = index($0, "KIND"); v = index($0, "VERSION"); next }
    /^[^ ]/ { if (substr($0, k - 1, 1) != " " || substr($0, k, 1) == " " || substr($0, v - 1, 1) != " " || substr($0, v, 1) !~ /[0-9]/) bad = 1 }
    END { exit bad }'; then
  passed=$((passed + 1))
else
  echo "FAIL: demir plugins: columns do not line up"; "$demir" plugins | head -30; failures=$((failures + 1))
fi
expect 0 "\"id\": \"gpr\"" -- "$demir" plugins --json --kind tie_break_rule
expect 0 "cost_epsilon: 1.0e-9" -- "$demir" plugins describe gpr
expect 2 "no plugin with id 'gp'; did you mean 'gpr'\?" -- "$demir" plugins describe gp
expect 2 "unknown plugin kind 'physics'" -- "$demir" plugins --kind physics
expect 2 "unknown command 'no-such-command'" -- "$demir" no-such-command
expect 2 "unknown command 'plugin'; did you mean 'plugins'\?" -- "$demir" plugin

# Command-line numbers are refused, never wrapped, saturated or ignored (issue 15).
warmup=$src/configs/warmup.yaml
expect 2 "^--seed '-3': expected an integer from 0 to 18446744073709551615$" -- "$demir" run "$warmup" -q --out "$tmp/o" --seed -3
expect 2 "^--seed '99999999999999999999': expected an integer from 0 to 18446744073709551615$" \
  -- "$demir" run "$warmup" -q --out "$tmp/o" --seed 99999999999999999999
expect 2 "^--seed '1e3': expected an integer" -- "$demir" world "$warmup" -q --out "$tmp/o" --seed 1e3
expect 2 "^--seed '-1': expected an integer" -- "$demir" launch "$warmup" -q --out "$tmp/o" --seed -1
expect 2 "^--fail 'r2@1801': TIME is past the config's time limit \(1800 s\)$" -- "$demir" run "$warmup" -q --out "$tmp/o" --fail r2@1801

echo "$passed passed, $failures failed"
[[ $failures == 0 ]]
