#!/usr/bin/env bash
# Issue 14 item 9: `demir launch` survives a dead agent. One agent process is killed with
# kill -9 while the mission runs; the world goes on without it (its robot stands still and the
# others presume it failed), the mission ends, launch exits 0 or 3 with the usual outputs, and
# summary.json names the lost agent.
source "$(dirname "$0")/expect.sh"

# Three robots, independent tasks of a few simulated seconds, paced to 10x wall time so the run
# is still going when the agent is killed (a few seconds of wall time in all).
cat >"$tmp/three.yaml" <<'YAML'
name: three
mission:
  mission: {name: three}
  tasks:
    - {id: a, type: work, relinfo: {duration: 8}}
    - {id: b, type: work, relinfo: {duration: 8}}
    - {id: c, type: work, relinfo: {duration: 8}}
    - {id: d, type: work, deps: [a, b, c], relinfo: {duration: 8}}
team: [{id: r1}, {id: r2}, {id: r3}]
world: abstract
transport: ideal
agent: {heartbeat_period: 0.5, failure_timeout: 2.0}
time_step: 0.1
time_limit: 120
YAML

timeout 90 "$demir" launch "$tmp/three.yaml" --out "$tmp/run" --quiet --agent-timeout 1 --realtime-factor 10 \
  --deterministic-summary >"$out" 2>"$err" &
timer=$!
# Once every robot joined (each agent says so in its log: --quiet keeps the world's join lines
# off stderr), kill r2's agent: a child of this launch (timeout's child), not of a test running
# beside this one.
for _ in $(seq 1 300); do
  [[ $(cat "$tmp/run/agents/"*.log 2>/dev/null | grep -c "joined the world") -ge 3 ]] && break
  sleep 0.05
done
sleep 0.3
launch=$(pgrep -P "$timer" | head -n 1)
victim=$(pgrep -P "${launch:-0}" -f -- "--robot r2 " | head -n 1)
check "r2's agent was not found running (stderr: $(head -c 300 "$err"))" test -n "$victim"
[[ -n $victim ]] && kill -9 "$victim"
wait "$timer"
status=$?
check "launch exited $status after the kill, expected 0 or 3: $(head -c 600 "$err")" test "$status" = 0 -o "$status" = 3
check "no summary.json" test -f "$tmp/run/summary.json"
lost_only_r2() {
  python3 - "$1" <<'PY'
import json, sys
robots = json.load(open(sys.argv[1]))["robots"]
assert robots["r2"]["agent_lost"].startswith("at t = "), robots["r2"]
assert [r for r in robots if "agent_lost" in robots[r]] == ["r2"], robots
PY
}
check "summary.json does not name r2's agent, and only it, as lost" lost_only_r2 "$tmp/run/summary.json"
check "distributed.json does not list r2 as dead" grep -q '"robot": "r2"' "$tmp/run/distributed.json"
check "events.jsonl does not end with mission_end" grep -q '"type":"mission_end"' <<<"$(tail -n 1 "$tmp/run/events.jsonl")"
check "launch did not say the world goes on" grep -q "agent r2 ended with status 137 .* the world goes on without it" "$err"
finish
