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
# Tests left out here, each 10 s to minutes under the sanitizers, that repeat on a
# larger or longer scale what shorter tests in this run already take through the same
# code (the sanitizers look for memory and undefined behaviour, which a code path shows
# at any size; the main build runs them all):
#  - the folded step on the main job (Determinism.OneAndTwoThreadsGiveIdenticalResults
#    takes the threads' paths);
#  - the tensile test on five cube sizes and the calibration on two
#    (TensileTest.LinearInMicroModulus, Calibration.AluminaAt20And650C);
#  - a bar's expansion in a steady gradient over 5 us of steps (ThermalExpansion's
#    heated face conducts and expands through the same code);
#  - three statistics of a 3,000-element packing (Packing.SameSeedSameBodyBitForBit
#    packs, Packing.AfterFloaterEliminationEveryElementHasItsBeams bonds floaters).
left_out="Determinism.FoldedStepMatchesTheGeneralStep|TensileTest.ConvergesWithSampleSize"
left_out+="|Calibration.CalibratedValuesAgainstSampleSize"
left_out+="|ThermalExpansion.LinearGradientIsTakenWithoutStress"
left_out+="|Packing.DenseRandomAndSmallOverlaps|Packing.RadiiStayInTheDispersion"
left_out+="|Packing.IsotropicBeamDirections"
ctest --test-dir build-asan -j"$(nproc)" -L "unit|verification" --output-on-failure --timeout 1500 \
      -E "^(${left_out})$"
