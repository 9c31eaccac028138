#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (tests/fuzz, docs/fuzzing.md) and runs each one for its
# share of SECONDS (default 60 in all), after replaying the committed regression inputs.
# Fails on any crash, sanitizer report, timeout or broken property; the input that caused it is
# left in $build/artifacts/<target>/ and the fuzzer's log in $build/logs/<target>.log.
#   scripts/fuzz.sh [SECONDS]       DEMIR_FUZZ_BUILD_DIR (default build-fuzz), DEMIR_JOBS (default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
total=${1:-60}
if ! [[ "$total" =~ ^[0-9]+$ ]] || ((total < 1)); then
  echo "usage: scripts/fuzz.sh [SECONDS]  (a whole number of seconds, at least 1)" >&2
  exit 2
fi
build=${DEMIR_FUZZ_BUILD_DIR:-build-fuzz}
mkdir -p "$build"
build=$(cd "$build" && pwd)
targets=(protocol frame config psplib)

DEMIR_WITH_FUZZ=1 bash scripts/install-deps.sh
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DDEMIR_BUILD_FUZZ=ON -DDEMIR_BUILD_TESTS=OFF -DDEMIR_BUILD_BENCH=OFF
fi
# Only the fuzz targets and the kernel modules they compile (tests/fuzz/CMakeLists.txt), not the whole project.
cmake --build "$build" -j "${DEMIR_JOBS:-2}" --target "${targets[@]/#/fuzz_}" fuzz_seed_corpus

# Seeds are regenerated each run so they stay valid if an encoding changes; the committed copies
# in tests/fuzz/corpus/ are what a reader of the repository sees.
"$build/bin/fuzz_seed_corpus" protocol "$build/seeds/protocol"
"$build/bin/fuzz_seed_corpus" frame "$build/seeds/frame"
seeds_of() {
  case "$1" in
    protocol) echo "$repo/tests/fuzz/corpus/protocol $build/seeds/protocol" ;;
    frame) echo "$repo/tests/fuzz/corpus/frame $build/seeds/frame" ;;
    config) echo "$repo/missions $repo/configs $repo/tests/config/data" ;;
    psplib) echo "$repo/tests/psplib/data" ;;
  esac
}

failed=()
mkdir -p "$build/logs"
for t in "${targets[@]}"; do
  bin="$build/bin/fuzz_$t"
  reg="$repo/tests/fuzz/regressions/$t"
  if [[ -d "$reg" ]] && compgen -G "$reg/*" >/dev/null; then
    echo "fuzz: $t: replaying $(ls "$reg" | wc -l) regression input(s)"
    "$bin" "$reg"/* >"$build/logs/$t-regressions.log" 2>&1 || {
      tail -n 40 "$build/logs/$t-regressions.log"
      failed+=("$t (regression)")
    }
  fi
done

share=$((total / ${#targets[@]}))
((share >= 1)) || share=1
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  extra=()
  [[ "$t" == config ]] && extra+=(-dict="$repo/tests/fuzz/config.dict")
  echo "fuzz: $t for ${share}s"
  # New inputs go to the first folder only; the seed folders are read.
  # shellcheck disable=SC2046
  if "$build/bin/fuzz_$t" -max_total_time="$share" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "${extra[@]}" "$corpus" $(seeds_of "$t") >"$build/logs/$t.log" 2>&1; then
    grep -E '^(stat::number_of_executed_units|Done)' "$build/logs/$t.log" | tr '\n' ' '
    echo
  else
    tail -n 60 "$build/logs/$t.log"
    echo "fuzz: $t FAILED; inputs in $artifacts/, log in $build/logs/$t.log" >&2
    failed+=("$t")
  fi
done

if ((${#failed[@]})); then
  echo "fuzz: failures in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no findings in ${#targets[@]} targets (${share}s each)"
