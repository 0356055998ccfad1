#!/usr/bin/env bash
# Builds abrade with AddressSanitizer and UndefinedBehaviorSanitizer (ABRADE_SANITIZE)
# in ./build-asan and runs the unit and verification tests under them, but for the
# long ones listed below. Any report fails the test that triggered it.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1: sanitizers want some optimisation to run at a useful speed, -g1 for the
# stack traces; both keep the compile time of this second build short.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DABRADE_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DABRADE_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)" >/dev/null
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Instrumented code runs 3-10x slower. Left to the main build: the long runs whose
# code paths shorter tests here already take (the accuracy study's dozen runs; the
# calibration sweeps, which Commands.CalibrateReachesTheTargets covers; the largest
# tensile and conduction samples; all but one packing test; the 10,000-step and
# SIGTERM runs; the step-order and divergence sweeps).
long='^(study_small|Calibration\.|TensileTest\.ConvergesWithSampleSize|'
long+='HeatClosedForm\.SteadyBarLinearProfileAndFlux|Packing\.(SameSeed|RadiiStay|Isotropic)|'
long+='Dynamics\.(EnergyOfUndamped|EnergyErrorIsSecondOrder|StepAboveTheEstimate)|'
long+='Restart\.Sigterm)'
ctest --test-dir build-asan -j"$(nproc)" -L "unit|verification" -E "$long" --output-on-failure \
      --timeout 1500
