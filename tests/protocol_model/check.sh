#!/usr/bin/env bash
# Model-checks coalition.pml with SPIN: an exhaustive safety search within the budgets given as
# -D flags (e.g. -DLOSS=1 -DREORDER=0). Exit 0 iff the search completed with no assertion
# violated; otherwise prints the counterexample, event by event (docs/protocol.md, The model).
# PAN_W: log2 of the hash table's slots (26: 64 M; a table much smaller than the state count
# costs time in collisions, not coverage); MEMLIM_MB: the search's memory limit.
set -euo pipefail
model=$(cd "$(dirname "$0")" && pwd)/coalition.pml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$model" .
spin -a "$@" coalition.pml >/dev/null
# -O0: pan.c of this model takes ~55 s to compile at -O2 and ~8 s at -O0, while the search is
# only ~1.6 times slower; at CI sizes the compile dominated.
cc -O0 -DSAFETY -DCOLLAPSE -DMEMLIM=${MEMLIM_MB:-4096} -o pan pan.c
./pan -m1000000 -w${PAN_W:-26} >pan.out 2>&1 || true
grep -E "errors:|states, stored|elapsed" pan.out
if grep -q "errors: 0" pan.out && ! grep -q "Search not completed" pan.out; then
  echo "coalition.pml $*: no violation"
  exit 0
fi
echo "coalition.pml $*: VIOLATION (or incomplete search); counterexample:"
grep -m1 -E "^pan:1:|out of memory" pan.out || true
[[ -f coalition.pml.trail ]] && spin -t "$@" coalition.pml | grep -Ev '^\s*$|^\s*[a-z_]+(\[[0-9]+\])? = ' | head -80
exit 1
