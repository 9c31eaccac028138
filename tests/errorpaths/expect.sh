# Sourced by the errorpaths tests. Usage of a test: TEST.sh DEMIR_BINARY FAULTY_PLUGIN_DIR SOURCE_DIR
set -u
demir=$1 faulty=$2 here=$3
failures=0 passed=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
out=$tmp/out err=$tmp/err

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run_demir ARGS...: runs demir (60 s at most), stdout to $out, stderr to $err, status in $status.
run_demir() {
  timeout 60 "$demir" "$@" >"$out" 2>"$err"
  status=$?
}

# refuses STATUS PATTERN -- ARGS...: demir ARGS exits STATUS, not by a signal, and says exactly
# one line on stderr, which matches the extended regular expression PATTERN.
refuses() {
  local want=$1 pattern=$2; shift 3
  run_demir "$@"
  local lines
  lines=$(grep -c . "$err")
  if [[ $status != "$want" ]]; then
    fail "'demir $*' exited $status, expected $want"; head -20 "$err"; return 1
  elif [[ $lines != 1 ]]; then
    fail "'demir $*' wrote $lines lines on stderr, expected one"; head -20 "$err"; return 1
  elif ! grep -qE -- "$pattern" "$err"; then
    fail "'demir $*' said '$(head -c 400 "$err")', expected /$pattern/"; return 1
  fi
  passed=$((passed + 1))
}

# check DESCRIPTION COMMAND...: COMMAND succeeds.
check() {
  local what=$1; shift
  if "$@"; then passed=$((passed + 1)); else fail "$what"; fi
}

finish() {
  echo "$passed passed, $failures failed"
  [[ $failures == 0 ]]
}
