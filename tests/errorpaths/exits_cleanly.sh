#!/usr/bin/env bash
# Issue 15 item 1: every error path exits cleanly. These three once printed their message and
# then died of SIGSEGV (exit 139): the plugin's exception outlived the plugin's library. Now the
# plugin boundary hands the kernel its own copy, and each is one line with exit status 2.
source "$(dirname "$0")/expect.sh"

# A kinematic arena too small for its robots: the world refuses to place them.
cat >"$tmp/crowded.yaml" <<'YAML'
name: crowded
mission:
  mission: {name: crowded}
  arena: {size: [0.2, 0.2]}
  tasks: [{id: a, type: work, relinfo: {duration: 1}}]
team: {generate: {count: 8, prefix: r}}
world: kinematic
YAML
refuses 2 "^cannot place robot 'r[0-9]+' without overlap" -- run "$tmp/crowded.yaml" --out "$tmp/o1" --quiet

# A zmq_radio tcp endpoint that cannot be bound: an address of no interface here, and one that
# is no address at all, at the endpoint's line and column (tests/bad_inputs has validate say the same).
for ep in tcp://10.255.255.1:5555 tcp://256.1.1.1:5555; do
  cat >"$tmp/radio.yaml" <<YAML
name: radio
mission:
  mission: {name: radio}
  tasks: [{id: a, type: work, relinfo: {duration: 1}}]
team: [{id: r1}]
world: abstract
transport: {id: zmq_radio, params: {endpoint: "$ep"}}
YAML
  refuses 2 "^$tmp/radio.yaml:7:[0-9]+: cannot bind '$ep' on this machine: " -- run "$tmp/radio.yaml" --out "$tmp/o2" --quiet
done

# A generated team of 100 000 robots (ten generate entries at the limit of 10 000 each).
{
  echo "name: huge"
  echo "mission:"
  echo "  mission: {name: huge}"
  echo "  tasks: [{id: a, type: work, relinfo: {duration: 1}}]"
  echo "team:"
  for i in 0 1 2 3 4 5 6 7 8 9; do echo "  - {generate: {count: 10000, prefix: g${i}_}}"; done
  echo "world: kinematic"
} >"$tmp/huge.yaml"
refuses 2 "" -- run "$tmp/huge.yaml" --out "$tmp/o3" --quiet

finish
