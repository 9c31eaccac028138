#!/usr/bin/env bash
# `demir campaign` as a user meets it. Usage: test_campaign.sh DEMIR_BINARY PLUGIN_DIR MODE
#   cli: bad input (exit 2), a campaign whose runs miss a shrunk bound (exit 1, each failing
#        run reproduced by `demir run` from its folder, event for event), the same campaign
#        whatever --jobs
#   ci:  the bounded campaign CI runs (docs/reliability.md): 200 runs, clean (exit 0)
set -u
demir=$1 plugins=$2 mode=$3
export DEMIR_PLUGIN_PATH=$plugins
failures=0 passed=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { passed=$((passed + 1)); }

# expect STATUS PATTERN -- COMMAND...: exit status and combined output (extended regex).
expect() {
  local want=$1 pattern=$2; shift 3
  local out status
  out=$("$@" 2>&1); status=$?
  if [[ $status != "$want" ]]; then fail "'$*' exited $status, expected $want"; echo "$out" | tail -30; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "'$*' output lacks /$pattern/"; echo "$out" | tail -30; return; fi
  ok
}

if [[ $mode == cli ]]; then
  expect 2 "--worlds: unknown 'mars'" -- "$demir" campaign --worlds kinematic,mars --out "$tmp/x"
  expect 2 "--radios: unknown 'wifi'" -- "$demir" campaign --radios wifi --out "$tmp/x"
  expect 2 "--runs must be" -- "$demir" campaign --runs 0 --out "$tmp/x"
  expect 2 "--jobs must be" -- "$demir" campaign --jobs 0 --out "$tmp/x"
  expect 2 "--failure-share" -- "$demir" campaign --failure-share 2 --out "$tmp/x"

  # A bound a thousand times too short: every run is achievable and misses it.
  missed=$tmp/missed
  expect 1 "time_limit +3 run" -- "$demir" campaign --runs 3 --seed 9 --worlds kinematic,abstract --radios ideal,clean \
    --failure-share 0 --bound-factor 0.001 -q --out "$missed"
  [[ $(wc -l <"$missed/campaign.csv") == 4 ]] && ok || fail "campaign.csv has not 3 rows"
  grep -q '"runs_with_violations": 3' "$missed/summary.json" && ok || fail "summary.json does not count 3 violating runs"
  for run in run0 run1 run2; do
    dir=$missed/failures/$run
    grep -q "^time_limit: " "$dir/violations.txt" && ok || fail "$run: violations.txt lacks the time_limit violation"
    # The folder alone reproduces the run, event for event.
    expect 3 "time limit" -- "$demir" run "$dir/config.yaml" --out "$tmp/repro_$run" --deterministic-summary
    cmp -s "$dir/events.jsonl" "$tmp/repro_$run/events.jsonl" && ok || fail "$run: demir run gives other events"
  done
  [[ ! -d $missed/runs ]] && ok || fail "passing runs' folders were left behind"

  # The same campaign on one thread or two.
  "$demir" campaign --runs 24 --seed 5 --max-tasks 3 --max-robots 3 --jobs 1 -q --out "$tmp/j1" >/dev/null
  "$demir" campaign --runs 24 --seed 5 --max-tasks 3 --max-robots 3 --jobs 2 -q --out "$tmp/j2" >/dev/null
  cmp -s "$tmp/j1/campaign.csv" "$tmp/j2/campaign.csv" && ok || { fail "--jobs changes campaign.csv"; diff "$tmp/j1/campaign.csv" "$tmp/j2/campaign.csv" | head; }
elif [[ $mode == ci ]]; then
  # The abstract and kinematic worlds over every radio but the loss-free zmq_radio (ideal, short
  # range, loss, delay, all of them at once), with crashes in half the runs. box2d stays out:
  # its runs miss the time bound far more often (docs/reliability.md, Campaign).
  expect 0 "^all +200 " -- "$demir" campaign --runs 200 --seed 2026 --jobs 2 --max-tasks 4 --max-robots 4 \
    --worlds abstract,kinematic --radios ideal,range,loss,delay,mixed --out "$tmp/ci"
  [[ $(wc -l <"$tmp/ci/campaign.csv") == 201 ]] && ok || fail "campaign.csv has not 200 rows"
  # box2d over the ideal radio without crashes: physics and task types alone. Coalitions that
  # could not gather and robots blind to the teammate they pushed made 91 of these 200 fail.
  expect 0 "^all +200 +200 +200 +0$" -- "$demir" campaign --runs 200 --seed 2026 --jobs 2 --max-tasks 4 --max-robots 4 \
    --worlds box2d --radios ideal --failure-share 0 --out "$tmp/ci_box2d"
else
  echo "unknown mode $mode"; exit 2
fi

echo "$passed passed, $failures failed"
[[ $failures == 0 ]]
