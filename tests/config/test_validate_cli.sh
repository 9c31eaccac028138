#!/usr/bin/env bash
# `demir validate` as a user meets it: its output and exit status (0 valid, 2 bad input).
# Usage: test_validate_cli.sh DEMIR_BINARY PLUGIN_DIR SOURCE_DIR
set -u
demir=$1 plugins=$2 src=$3
export DEMIR_PLUGIN_PATH=$plugins
data=$src/tests/config/data
failures=0 passed=0

# expect STATUS PATTERN -- COMMAND...: checks the exit status and that the combined output
# matches the extended regular expression PATTERN.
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

cd "$src" || exit 1
expect 0 "^configs/warmup.yaml: ok \(6 tasks, 4 robots, plugins: world=kinematic transport=zmq_radio tie_break=gpr task_type=work\)$" \
  -- "$demir" validate configs/warmup.yaml
expect 0 "^missions/warmup.yaml: ok \(6 tasks, 0 robots, plugins: task_type=work\)$" -- "$demir" validate missions/warmup.yaml
expect 2 "cycle.yaml:4:5: dependency cycle: b -> a -> b" -- "$demir" validate "$data/cycle.yaml"
expect 2 "cycle.yaml: 1 error$" -- "$demir" validate "$data/cycle.yaml"
expect 2 "bad_config.yaml:4:50: 'max_speed': expected a positive number \(m/s\), found -1" -- "$demir" validate "$data/bad_config.yaml"
expect 2 "bad_config.yaml:5:5: duplicate robot id 'r1'" -- "$demir" validate "$data/bad_config.yaml"
expect 2 "bad_config.yaml:6:12: unknown selection 'dptts'; did you mean 'dptss'\?" -- "$demir" validate "$data/bad_config.yaml"
expect 2 "small_mission.yaml:5:53: task 'carry' needs 2 robots with \[gripper\], but only 1 robot of the team has them \(r1\)" -- "$demir" validate "$data/bad_config.yaml"
expect 2 "bad_config.yaml: 4 errors$" -- "$demir" validate "$data/bad_config.yaml"
expect 2 "unknown_world_config.yaml:6:8: no world_model plugin with id 'kinematc'; did you mean 'kinematic'\?" \
  -- "$demir" validate "$data/unknown_world_config.yaml"
expect 0 "unknown_world_config.yaml: ok \(2 tasks, 2 robots" -- "$demir" validate --no-plugins "$data/unknown_world_config.yaml"
expect 2 "nope.yaml: cannot read: no such file" -- "$demir" validate nope.yaml
# Every file is checked even after a bad one; the status is the worst.
expect 2 "missions/warmup.yaml: ok" -- "$demir" validate "$data/cycle.yaml" missions/warmup.yaml
expect 2 "is required|FILE" -- "$demir" validate

echo "$passed passed, $failures failed"
[[ $failures == 0 ]]
