#!/usr/bin/env bash
# Builds the case-reader fuzzer (clang, libFuzzer + ASan + UBSan) and runs it: every
# input in tests/fuzz/regressions once (the crashes it ever found), then SECONDS of
# fuzzing from the shipped and the malformed cases.
#   bash scripts/fuzz.sh [BUILD_DIR] [SECONDS]      (default build/fuzz, 60 s)
# A crash leaves its input as BUILD_DIR/crash-*: fix the bug, then add the file to
# tests/fuzz/regressions.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build/fuzz}
seconds=${2:-60}
command -v clang++ >/dev/null || { echo "fuzz: clang++ missing (apt-get install clang)"; exit 1; }
cmake -S "$src/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null
fuzz=$build/fuzz_case_file
shopt -s nullglob
regressions=("$src"/tests/fuzz/regressions/*)
if [ ${#regressions[@]} -gt 0 ]; then
  "$fuzz" "${regressions[@]}" 2>&1 | tail -1
  echo "fuzz: ${#regressions[@]} regression inputs pass"
fi
seeds=$build/seeds
rm -rf "$seeds" "$build/corpus"; mkdir -p "$seeds" "$build/corpus"
i=0; for f in "$src"/cases/*.toml "$src"/cases/*/*.toml "$src"/tests/data/bad_cases/*.toml; do
  cp "$f" "$seeds/seed_$((i++)).toml"; done
rc=0
"$fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -seed=1 \
  -print_final_stats=1 -artifact_prefix="$build/crash-" "$build/corpus" "$seeds" \
  >"$build/fuzz.log" 2>&1 || rc=$?
grep -E "^(stat::number_of_executed_units|stat::new_units_added|Done)" "$build/fuzz.log" || true
if [ "$rc" -ne 0 ]; then
  tail -40 "$build/fuzz.log"
  echo "fuzz: FAILED (exit $rc); the input is in $build/crash-*"
  exit 1
fi
echo "fuzz: $seconds s without a crash"
