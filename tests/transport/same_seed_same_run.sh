#!/bin/sh
# One shipped config, run twice with the same seed through `demir run`: the three outputs must
# be byte-identical (summary without wall-clock timings). The shipped configs run on zmq_radio,
# where this holds only because settling makes delivery independent of socket timing
# (docs/transport.md, "Determinism").
# usage: same_seed_same_run.sh DEMIR CONFIG WORK_DIR
set -eu
demir=$1 config=$2 work=$3
rm -rf "$work"
for run in a b; do
  "$demir" run "$config" --seed 1 --out "$work/$run" --quiet --deterministic-summary || {
    status=$?
    # 3 = not achieved is still an output to compare; anything else is a failure of the run.
    [ "$status" -eq 3 ] || { echo "demir run $config exited $status"; exit 1; }
  }
done
for f in events.jsonl summary.json trajectories.csv; do
  [ -s "$work/a/$f" ] || { echo "$config: no $f written"; exit 1; }
  cmp "$work/a/$f" "$work/b/$f" || { echo "$config: same seed, different $f"; exit 1; }
done
grep -q '"messages_sent": [1-9]' "$work/a/summary.json" || { echo "$config: no message sent, nothing was compared"; exit 1; }
echo "$config: two runs with seed 1 are byte-identical"
