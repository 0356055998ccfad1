#!/usr/bin/env bash
# Builds abrade with AddressSanitizer and UndefinedBehaviorSanitizer (ABRADE_SANITIZE)
# in ./build-asan and runs the unit and verification tests under them. Any report
# fails the test that triggered it.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1: sanitizers want some optimisation to run at a useful speed, -g1 for the
# stack traces; both keep the compile time of this second build short.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DABRADE_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DABRADE_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)" >/dev/null
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Three tests are left out here, each half a minute or more under the sanitizers, that
# repeat on a larger or longer scale what shorter tests in this run already take through
# the same code: the folded step on the main job
# (Determinism.OneAndTwoThreadsGiveIdenticalResults takes the threads' paths), the
# tensile test on five cube sizes (TensileTest.LinearInMicroModulus) and a bar's
# expansion in a steady gradient over 5 us of steps (ThermalExpansion's heated face
# conducts and expands through the same code). The main build runs all three.
ctest --test-dir build-asan -j"$(nproc)" -L "unit|verification" --output-on-failure --timeout 1500 \
      -E "^(Determinism.FoldedStepMatchesTheGeneralStep|TensileTest.ConvergesWithSampleSize|ThermalExpansion.LinearGradientIsTakenWithoutStress)$"
