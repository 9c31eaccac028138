#!/usr/bin/env bash
# Model-checks coalition.pml with SPIN: an exhaustive safety search within the budgets given as
# -D flags (e.g. -DLOSS=0 -DREORDER=1). Exit 0 iff the search completed with no assertion
# violated; otherwise prints the counterexample, event by event (docs/protocol.md, The model).
set -euo pipefail
model=$(cd "$(dirname "$0")" && pwd)/coalition.pml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$model" .
spin -a "$@" coalition.pml >/dev/null
cc -O2 -DSAFETY -DCOLLAPSE -DMEMLIM=${MEMLIM_MB:-4096} -o pan pan.c
./pan -m1000000 >pan.out 2>&1 || true
grep -E "errors:|states, stored|elapsed" pan.out
if grep -q "errors: 0" pan.out && ! grep -q "Search not completed" pan.out; then
  echo "coalition.pml $*: no violation"
  exit 0
fi
echo "coalition.pml $*: VIOLATION (or incomplete search); counterexample:"
[[ -f coalition.pml.trail ]] && spin -t "$@" coalition.pml | grep -Ev '^\s*$|^\s*[a-z_]+(\[[0-9]+\])? = ' | head -80
exit 1
