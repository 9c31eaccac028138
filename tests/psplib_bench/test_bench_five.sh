#!/usr/bin/env bash
# Usage: test_bench_five.sh DEMIR DATA_DIR WORK_DIR
set -euo pipefail
demir=$1 data=$2 work=$3
mkdir -p "$work"
out="$work/bench_five.out" csv="$work/bench_five.csv"
fail() { echo "FAIL: $*"; cat "$out"; exit 1; }
"$demir" bench psplib "$data" --jobs 2 --csv "$csv" > "$out" 2> "$work/bench_five.err" || fail "exit status $?"
grep -Eq '^5 instances from .*, 2 job\(s\), time step 1 s, seed 1, traffic lean$' "$out" || fail "header line"
grep -Eq '^dptss +5/5 +[0-9]+\.[0-9]{2} +[0-9]+\.[0-9]{2} +j30[0-9_]+ +[0-9.]+ +[0-9.]+$' "$out" || fail "dptss row"
grep -Eq '^greedy +5/5 +[0-9]+\.[0-9]{2} +[0-9]+\.[0-9]{2} +j30[0-9_]+ +[0-9.]+ +[0-9.]+$' "$out" || fail "greedy row"
grep -Eq '^mean makespan dptss / greedy: [0-9.]+$' "$out" || fail "ratio line"
grep -Eq '^elapsed [0-9.]+ s$' "$out" || fail "elapsed line"
# One row per run: achieved, and no makespan below the proven optimum (a feasible schedule).
[ "$(head -1 "$csv")" = "instance,policy,optimum,achieved,makespan,deviation,wall_s" ] || fail "csv header"
[ "$(tail -n +2 "$csv" | wc -l)" -eq 10 ] || fail "csv rows"
awk -F, 'NR > 1 && ($4 != 1 || $3 <= 0 || $5 + 1e-9 < $3) { bad = 1; print "bad row: " $0 } END { exit bad }' "$csv" ||
  fail "a run not achieved or below its optimum"
echo "ok"
