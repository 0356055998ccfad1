#!/usr/bin/env bash
# Two threads on a busy machine (issue 20): while a busy loop holds one core, the
# two-zone WFA case (cut to T_END) runs on one thread and on two, interleaved,
# ROUNDS times, for each setting: abrade's default (the thread pilot, run.threads =
# "follow", with the short spin the program sets itself), `all` (two threads every
# step, the same spin), `passive` (two threads every step, OMP_WAIT_POLICY=PASSIVE),
# libgomp's own default spin and a short spin (both every step). Prints each
# run's wall time and, per setting, the median of two threads over one.
# Last, the bonded step of the benchmarks the same way (passive waiting).
# Usage: scripts/busy_core.sh [BUILD_DIR] [ROUNDS] [T_END] [SETTINGS]
# (default ./build, 5 rounds, the whole 0.85 ms, settings "abrade passive libgomp";
# a setting spinN spins N rounds, GOMP_SPINCOUNT=N; build it first). Not a test: the figures
# depend on the machine and go to docs/speed.md with the date.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
rounds="${2:-5}"
t_end="${3:-0.85 ms}"
settings="${4:-abrade passive libgomp}"
abrade="$build/coupling/abrade"
out=$(mktemp -d)
busy() { while :; do :; done; }
busy &
busy_pid=$!
trap 'kill $busy_pid 2>/dev/null; rm -rf "$out"' EXIT
run() { # SETTING THREADS -> seconds
    local setting=$1 threads=$2 start end
    local env=(OMP_NUM_THREADS="$threads") args=()
    case "$setting" in
    abrade) ;;
    all) args+=(--set run.threads=all) ;;
    passive) env+=(OMP_WAIT_POLICY=PASSIVE) args+=(--set run.threads=all) ;;
    libgomp) env+=(GOMP_SPINCOUNT=300000) args+=(--set run.threads=all) ;;
    short) env+=(GOMP_SPINCOUNT=10000) args+=(--set run.threads=all) ;;
    spin*) env+=(GOMP_SPINCOUNT="${setting#spin}") args+=(--set run.threads=all) ;;
    esac
    start=$(date +%s.%N)
    env "${env[@]}" "$abrade" run cases/paper/wfa_two_zone.toml -q -o "$out/run" \
        --set "run.t_end=$t_end" --set output.vtk=false "${args[@]}" >/dev/null
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
# LABEL UNIT COMMAND...: ROUNDS rounds of `COMMAND... 1` then `COMMAND... 2` (each
# prints a time in UNIT); each round's ratio of two threads over one, and their median.
compare() {
    local label=$1 unit=$2 one two ratio r
    shift 2
    local ratios=()
    for ((r = 1; r <= rounds; r++)); do
        one=$("$@" 1)
        two=$("$@" 2)
        ratio=$(awk -v a="$one" -v b="$two" 'BEGIN { printf "%.3f", b / a }')
        ratios+=("$ratio")
        echo "$label round $r: one thread ${one} $unit, two threads ${two} $unit, ratio $ratio"
    done
    median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
    echo "$label: two threads / one thread, median of $rounds rounds: $median"
}
for setting in $settings; do
    compare "$setting" s run "$setting"
done
# The bonded step alone (the benchmark binary, which keeps libgomp's default
# unless told): passive waiting, as abrade sets it.
bench="$build/tests/bench/bench_mechanics"
step() { # THREADS -> ns per step
    OMP_WAIT_POLICY=PASSIVE "$bench" --benchmark_filter="BM_MechanicalStep/$1/" \
        --benchmark_min_time=1 2>/dev/null | awk '/real_time/ {print $2}'
}
if [ -x "$bench" ]; then compare "bonded step, passive waiting" ns step; fi
