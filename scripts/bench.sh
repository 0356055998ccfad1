#!/usr/bin/env bash
# The benchmarks behind the README's speed figures (issue 8), on an idle machine:
# every benchmark, one and two threads where a kernel is threaded, and the packing
# of the whole 41,671-element half sphere. The mechanical kernels run eight
# repetitions in random order (one thread and two threads interleaved, so a drift
# of the VM's speed hits both alike) and print medians, minima and the two-thread
# speed-up from each;
# the thermal ones three repetitions. Then the one-thread kernels pinned to each
# core, to show whether the cores differ.
# Usage: scripts/bench.sh [BUILD_DIR]   (default ./build; build it first)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$build/tests/bench/bench_mechanics" --benchmark_counters_tabular=true --benchmark_repetitions=8 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true | tee "$out"
# Two threads against one, from the medians' real times and from the fastest
# repetitions' (a shared VM can only slow a repetition down).
for stat in median min; do
  awk -v stat="$stat" '$0 ~ "_" stat " " { split($1, p, "/"); t[p[1] "/" p[2]] = $2 }
       END { for (k in t) { split(k, p, "/");
               if (p[2] == 1 && (p[1] "/2") in t)
                 printf "%s: two threads %.2fx one (%s)\n", p[1], t[k] / t[p[1] "/2"], stat } }' "$out"
done | sort
# One thread pinned to each core in turn: on a shared VM the cores need not run
# memory-bound kernels equally fast (a compute-only loop may not show it), and a
# one-thread time then depends on which core it got. Two threads against the
# faster core is the strict gain.
if command -v taskset > /dev/null; then
  for cpu in $(seq 0 $(($(nproc) - 1))); do
    echo "one thread on cpu $cpu:"
    taskset -c "$cpu" "$build/tests/bench/bench_mechanics" \
      --benchmark_filter='BM_(BeamKernel|ContactForces|MechanicalStep)/1/' \
      --benchmark_repetitions=4 --benchmark_report_aggregates_only=true 2> /dev/null |
      awk '/_median / { print "  " $1, $2, $3 }'
  done
fi
"$build/tests/bench/bench_thermal" --benchmark_counters_tabular=true --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
"$build/tests/bench/bench_packing" --benchmark_counters_tabular=true
