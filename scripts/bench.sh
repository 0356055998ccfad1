#!/usr/bin/env bash
# The benchmarks behind the README's speed figures (issue 8), on an idle machine:
# every benchmark, one and two threads where a kernel is threaded, and the packing
# of the whole 41,671-element half sphere. The mechanical kernels run eight
# repetitions in random order (one thread and two threads interleaved, so a drift
# of the VM's speed hits both alike) and print medians, minima and the two-thread
# speed-up from each; last, one run of the physical scene (the main job);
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
# one-thread time then depends on which core it got. From these, the two cores'
# combined speed, 1 / sum(1 / t_core), is the best two threads can do; the
# efficiency is that bound over the two-thread time, and twice it is the gain the
# same code would show on two equal cores. Four rounds of (each core alone, then
# two threads), so the host's changes hit all three alike; medians.
if command -v taskset > /dev/null; then
  pinned=$(mktemp)
  trap 'rm -f "$out" "$pinned"' EXIT
  kernels='BM_(BeamKernel|ContactForces|MechanicalStep)'
  for round in 1 2 3 4; do
    for cpu in $(seq 0 $(($(nproc) - 1))) two; do
      if [ "$cpu" = two ]; then
        "$build/tests/bench/bench_mechanics" --benchmark_filter="$kernels/2/" 2> /dev/null
      else
        taskset -c "$cpu" "$build/tests/bench/bench_mechanics" --benchmark_filter="$kernels/1/" \
          2> /dev/null
      fi | awk -v cpu="$cpu" '/^BM_/ { split($1, p, "/"); print cpu, p[1], $2 }' >> "$pinned"
    done
  done
  sort -k1,1 -k2,2 -k3,3n "$pinned" |
    awk '{ k = $1 " " $2; v[k, ++n[k]] = $3 }
         END { for (k in n) { split(k, c, " "); m = v[k, int((n[k] + 1) / 2)];
                 if (c[1] == "two") two[c[2]] = m; else { one[c[2], c[1]] = m; inv[c[2]] += 1 / m } }
               for (b in two) {
                 printf "%s: one thread", b
                 for (cpu = 0; (b, cpu) in one; ++cpu) printf " on cpu %d %d ns,", cpu, one[b, cpu]
                 printf " two threads %d ns: %.0f %% of the cores\x27 combined speed (%.2fx on equal cores)\n",
                        two[b], 100 / inv[b] / two[b], 2 / inv[b] / two[b] } }' | sort
fi
"$build/tests/bench/bench_thermal" --benchmark_counters_tabular=true --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
"$build/tests/bench/bench_packing" --benchmark_counters_tabular=true
# The physical scene's wall time (issue 18's 2-minute target for the bottom zone, on
# every core, settling included): one run of the main job, from its summary.json.
scene=$(mktemp -d)
"$build/coupling/abrade" run cases/grain_coupled_wfa.toml -q -o "$scene" --set output.vtk=false \
  > /dev/null
/usr/bin/python3 - "$scene/summary.json" << 'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("physical scene (cases/grain_coupled_wfa.toml, %d elements): %.1f s, settling %.1f s "
      "(%d steps), contact %d steps, mechanics %.1f s, heat %.1f s"
      % (s["n_elements"], s["wall_s"], s["settle_wall_s"], s["settle_steps"], s["steps"],
         s["mechanics_wall_s"], s["thermal_wall_s"]))
PY
rm -rf "$scene"
