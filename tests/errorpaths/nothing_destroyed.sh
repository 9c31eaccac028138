#!/usr/bin/env bash
# Issue 15 item 2: nothing outside the run's own folder is overwritten or removed. An ipc://
# endpoint whose path exists is refused (ZeroMQ would unlink it to bind); demir writes its
# outputs only into a folder it marked as its own, or where --overwrite says so, and never
# through a link.
source "$(dirname "$0")/expect.sh"

# mission FILE [TRANSPORT]: a one-robot run in a world without space.
mission() {
  cat >"$1" <<YAML
name: small
mission:
  mission: {name: small}
  tasks: [{id: a, type: work, relinfo: {duration: 1}}]
team: [{id: r1}, {id: r2}]
world: abstract
transport: ${2:-ideal}
time_step: 0.1
YAML
}
same() { [[ "$(cat "$1")" == "$2" ]]; }

# --- ipc:// endpoints -------------------------------------------------------------------------
echo "precious" >"$tmp/victim.txt"
mission "$tmp/ipc.yaml" "{id: zmq_radio, params: {endpoint: \"ipc://$tmp/victim.txt\"}}"
refuses 2 "ipc\.yaml:[0-9]+:[0-9]+: 'ipc://$tmp/victim.txt': '$tmp/victim.txt' exists and is a file" -- \
  run "$tmp/ipc.yaml" --out "$tmp/o_ipc" --quiet
check "victim.txt was changed by demir run" same "$tmp/victim.txt" precious
mkdir "$tmp/victim_dir"
mission "$tmp/ipc_dir.yaml" "{id: zmq_radio, params: {endpoint: \"ipc://$tmp/victim_dir\"}}"
refuses 2 "exists and is a folder" -- run "$tmp/ipc_dir.yaml" --out "$tmp/o_ipc" --quiet
check "the folder was removed" test -d "$tmp/victim_dir"
# The world's control socket, under the same rule.
mission "$tmp/plain.yaml"
refuses 2 "^cannot bind the world's control socket to 'ipc://$tmp/victim.txt': .* exists and is a file" -- \
  world "$tmp/plain.yaml" --bind "ipc://$tmp/victim.txt" --out "$tmp/o_world" --quiet
check "victim.txt was changed by demir world" same "$tmp/victim.txt" precious
# A path that does not exist is this run's: bound, used, and gone after the run.
mission "$tmp/ipc_ok.yaml" "{id: zmq_radio, params: {endpoint: \"ipc://$tmp/fresh.sock\"}}"
run_demir run "$tmp/ipc_ok.yaml" --out "$tmp/o_ipc_ok" --quiet
check "a fresh ipc path: exit $status, $(head -c 300 "$err")" test "$status" = 0
check "the run left its socket behind" test ! -e "$tmp/fresh.sock"
run_demir run "$tmp/ipc_ok.yaml" --out "$tmp/o_ipc_ok" --quiet
check "the same ipc path again: exit $status, $(head -c 300 "$err")" test "$status" = 0

# --- the output folder ------------------------------------------------------------------------
# A folder demir did not write, holding a file of the name demir writes: refused, untouched.
mkdir "$tmp/mine"
echo "my notes" >"$tmp/mine/notes.txt"
echo "my events" >"$tmp/mine/events.jsonl"
refuses 2 "^output folder '$tmp/mine' already holds 'events.jsonl', and demir did not write it .*--overwrite" -- \
  run "$tmp/plain.yaml" --out "$tmp/mine" --quiet
check "events.jsonl was changed" same "$tmp/mine/events.jsonl" "my events"
check "no summary.json may appear" test ! -e "$tmp/mine/summary.json"
# Asked to: demir's files are replaced, the others stay.
run_demir run "$tmp/plain.yaml" --out "$tmp/mine" --quiet --overwrite
check "--overwrite: exit $status, $(head -c 300 "$err")" test "$status" = 0
check "--overwrite did not write events.jsonl" grep -q mission_end "$tmp/mine/events.jsonl"
check "notes.txt was changed" same "$tmp/mine/notes.txt" "my notes"
# A folder demir wrote before (its marker): the next run replaces its files, as always.
rm "$tmp/mine/events.jsonl"
echo "an older run" >"$tmp/mine/events.jsonl"
run_demir run "$tmp/plain.yaml" --out "$tmp/mine" --quiet
check "a second run into demir's folder: exit $status, $(head -c 300 "$err")" test "$status" = 0
check "the second run did not replace events.jsonl" grep -q mission_end "$tmp/mine/events.jsonl"
check "notes.txt was changed" same "$tmp/mine/notes.txt" "my notes"
# A folder an older demir wrote (no marker, but its outputs as demir writes them) is demir's.
mkdir "$tmp/older"
cp "$tmp/mine/events.jsonl" "$tmp/mine/summary.json" "$tmp/older/"
run_demir run "$tmp/plain.yaml" --out "$tmp/older" --quiet
check "a folder of an older demir's outputs: exit $status, $(head -c 300 "$err")" test "$status" = 0
# A fresh folder is marked, and reused without a word.
run_demir run "$tmp/plain.yaml" --out "$tmp/fresh" --quiet
check "a fresh folder: exit $status" test "$status" = 0
check "a fresh folder is not marked as demir's" test -f "$tmp/fresh/.demir-output"
# A link among demir's names would write outside the folder: refused, even with the marker or --overwrite.
echo "outside" >"$tmp/outside.txt"
rm "$tmp/fresh/summary.json"
ln -s "$tmp/outside.txt" "$tmp/fresh/summary.json"
for flag in "" --overwrite; do
  refuses 2 "^output folder '$tmp/fresh': 'summary.json' is a link; demir writes its own summary.json there" -- \
    run "$tmp/plain.yaml" --out "$tmp/fresh" --quiet $flag
done
check "the file behind the link was changed" same "$tmp/outside.txt" outside
# --out naming a file.
echo "a file" >"$tmp/afile"
refuses 2 "^output folder '$tmp/afile' exists and is not a folder" -- run "$tmp/plain.yaml" --out "$tmp/afile" --quiet
check "the file was changed" same "$tmp/afile" "a file"
# demir launch claims its folder by the same rule, before any process starts.
mkdir "$tmp/mine2"
echo "my summary" >"$tmp/mine2/summary.json"
refuses 2 "^output folder '$tmp/mine2' already holds 'summary.json'" -- launch "$tmp/plain.yaml" --out "$tmp/mine2" --quiet
check "demir launch changed summary.json" same "$tmp/mine2/summary.json" "my summary"
finish
