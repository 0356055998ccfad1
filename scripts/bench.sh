#!/usr/bin/env bash
# The benchmarks behind the README's speed figures (issue 8), on an idle machine:
# every benchmark, three repetitions (medians printed), one and two threads where
# a kernel is threaded, and the packing of the whole 41,671-element half sphere.
# Usage: scripts/bench.sh [BUILD_DIR]   (default ./build; build it first)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
for b in bench_mechanics bench_thermal; do
  "$build/tests/bench/$b" --benchmark_counters_tabular=true --benchmark_repetitions=3 \
                          --benchmark_report_aggregates_only=true
done
"$build/tests/bench/bench_packing" --benchmark_counters_tabular=true
