#!/usr/bin/env bash
# Issue 15 item 9: a plugin that throws, from its constructor or from any call, is reported with
# its id; the run stops cleanly (never a signal), keeps what it recorded, and its summary says
# it is incomplete. Each faulty plugin (faulty_plugins/, real libraries found by the real
# loader) works until its planted fault: `fail_in: CALL`, `after: N`, `throw: KIND` (fault.hpp).
source "$(dirname "$0")/expect.sh"
export DEMIR_PLUGIN_PATH=$faulty

# config NAME KEY=VALUE...: writes $tmp/NAME.yaml, a three-robot mission of four tasks in a
# world without space, with the plugin choices given (world, transport, tie_break, type, task_params,
# cost) and the shipped ones otherwise.
config() {
  local name=$1; shift
  local world=abstract transport=ideal tie_break=gpr type=work task_params="{}" cost=""
  local kv
  for kv in "$@"; do eval "local ${kv%%=*}=\"\${kv#*=}\""; done
  {
    echo "name: $name"
    echo "mission:"
    echo "  mission: {name: $name}"
    echo "  tasks:"
    # a and b both need r3: their auctions award it at once, so the tie-break rule decides.
    echo "    - {id: a, type: $type, slots: [{capabilities: [x]}, {capabilities: [z]}], relinfo: {duration: 1}}"
    echo "    - {id: b, type: $type, slots: [{capabilities: [y]}, {capabilities: [z]}], relinfo: {duration: 1}}"
    echo "    - {id: c, type: $type, deps: [a], relinfo: {duration: 1}}"
    echo "    - {id: d, type: $type, deps: [a, b], relinfo: {duration: 1}}"
    echo "team: [{id: r1, capabilities: [x]}, {id: r2, capabilities: [y]}, {id: r3, capabilities: [z]}]"
    echo "world: $world"
    echo "transport: $transport"
    echo "tie_break: $tie_break"
    echo "task_types: {$type: $task_params}"
    [[ -n $cost ]] && echo "cost_functions: {$type: $cost}"
    echo "time_step: 0.1"
    echo "time_limit: 60"
  } >"$tmp/$name.yaml"
  echo "$tmp/$name.yaml"
}

# Each faulty plugin, without a fault, runs the mission to the end.
for choice in "world={id: faulty_world}" "transport={id: faulty_transport}" "tie_break={id: faulty_tiebreak}" \
              "type=faulty_task" "cost={id: faulty_cost}"; do
  cfg=$(config healthy "$choice")
  run_demir run "$cfg" --out "$tmp/healthy" --quiet
  check "healthy $choice: exit $status, $(head -c 300 "$err")" test "$status" = 0
done

# contained NAME STATUS PATTERN KEY=VALUE...: the run fails with STATUS and PATTERN (the plugin's
# id and its call) on one line; when it had begun, events.jsonl ends with mission_end
# "incomplete: ..." after what was recorded, and summary.json says incomplete.
contained() {
  local name=$1 want=$2 pattern=$3; shift 3
  local cfg
  cfg=$(config "$name" "$@")
  refuses "$want" "$pattern" -- run "$cfg" --out "$tmp/$name" --quiet || return
  [[ -f $tmp/$name/events.jsonl ]] || return 0  # it failed before the run began: nothing to keep
  local last
  last=$(tail -n 1 "$tmp/$name/events.jsonl")
  check "$name: events.jsonl ends with '$last'" grep -q '"type":"mission_end".*"reason":"incomplete: ' <<<"$last"
  check "$name: nothing recorded before the failure" test "$(wc -l <"$tmp/$name/events.jsonl")" -gt 1
  check "$name: summary.json does not say incomplete" grep -q '"incomplete": true' "$tmp/$name/summary.json"
  check "$name: summary.json's robots are missing" grep -q '"r2"' "$tmp/$name/summary.json"
}

# Constructors: refused as the plugin failing to start, at the config's line, exit 2.
contained ctor_world 2 "world_model plugin 'faulty_world' .*failed to start: planted fault" \
  "world={id: faulty_world, params: {fail_in: constructor}}"
contained ctor_task 2 "task_type plugin 'faulty_task' .*failed to start: planted fault" \
  type=faulty_task "task_params={fail_in: constructor}"
contained ctor_cost 2 "cost_function plugin 'faulty_cost' .*failed to start: planted fault" \
  "cost={id: faulty_cost, params: {fail_in: constructor, throw: runtime_error}}"
contained ctor_tiebreak 2 "tie_break_rule plugin 'faulty_tiebreak' .*failed to start: unknown exception" \
  "tie_break={id: faulty_tiebreak, params: {fail_in: constructor, throw: int}}"
contained ctor_transport 2 "transport plugin 'faulty_transport' .*failed to start: planted fault" \
  "transport={id: faulty_transport, params: {fail_in: constructor}}"

# Calls before the run begins: reported, nothing written (validate() at the task it failed on).
contained setup_world 1 "^error: world_model plugin 'faulty_world' failed in setup\(\): planted fault" \
  "world={id: faulty_world, params: {fail_in: setup}}"
contained validate_task 2 ":[0-9]+:[0-9]+: task type 'faulty_task' failed to validate task 'a': task_type plugin 'faulty_task' failed in validate\(\): planted fault" \
  type=faulty_task "task_params={fail_in: validate}"
contained open_transport 1 "^error: transport plugin 'faulty_transport' failed in open\(\): planted fault" \
  "transport={id: faulty_transport, params: {fail_in: open}}"

# Calls during the run, with each kind of throw: an exception class of the plugin's own library
# (own), std::runtime_error, an int, bad input (exit 2).
contained step_world 1 "^error: world_model plugin 'faulty_world' failed in step\(\): planted fault in faulty_world step \(call 13\)" \
  "world={id: faulty_world, params: {fail_in: step, after: 12}}"
contained robot_world 1 "^error: world_model plugin 'faulty_world' failed in robot\(\): threw something that is not a std::exception" \
  "world={id: faulty_world, params: {fail_in: robot, after: 40, throw: int}}"
contained send_transport 1 "^error: transport plugin 'faulty_transport' failed in send\(\): planted fault" \
  "transport={id: faulty_transport, params: {fail_in: send, after: 10}}"
contained receive_transport 2 "^planted fault in faulty_transport receive" \
  "transport={id: faulty_transport, params: {fail_in: receive, after: 30, throw: input}}"
contained step_task 1 "^error: task_type plugin 'faulty_task' failed in TaskExecution::step\(\): planted fault" \
  type=faulty_task "task_params={fail_in: step, after: 5, throw: runtime_error}"
contained start_task 1 "^error: task_type plugin 'faulty_task' failed in start\(\): planted fault" \
  type=faulty_task "task_params={fail_in: start, after: 1}"
contained cost_cost 1 "^error: cost_function plugin 'faulty_cost' failed in cost\(\): planted fault" \
  "cost={id: faulty_cost, params: {fail_in: cost, after: 3}}"
contained wins_tiebreak 1 "^error: tie_break_rule plugin 'faulty_tiebreak' failed in wins\(\): planted fault" \
  "tie_break={id: faulty_tiebreak, params: {fail_in: wins}}"

finish
