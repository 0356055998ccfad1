# Benchmarks print figures; they assert nothing about speed. ctest runs a short
# pass of each (the label `bench`, in CI beside other tests, so its figures are
# only indicative); the README's figures come from scripts/bench.sh on an idle
# machine: every benchmark, repeated, with the 41,671-element packing.
add_executable(bench_packing bench_packing.cpp)
target_link_libraries(bench_packing PRIVATE abrade_core benchmark::benchmark)
add_test(NAME bench_packing COMMAND bench_packing --benchmark_counters_tabular=true
                                    --benchmark_filter=BM_PackHalfSphere/5448)

add_executable(bench_mechanics bench_mechanics.cpp)
target_link_libraries(bench_mechanics PRIVATE abrade_mechanics benchmark::benchmark)
# The short pass leaves out the half-sphere kernels (45 s of packing).
add_test(NAME bench_mechanics COMMAND bench_mechanics --benchmark_counters_tabular=true
                                      --benchmark_min_time=0.1
                                      --benchmark_filter=-HalfSphere)

add_executable(bench_thermal bench_thermal.cpp)
target_link_libraries(bench_thermal PRIVATE abrade_thermal benchmark::benchmark)
add_test(NAME bench_thermal COMMAND bench_thermal --benchmark_counters_tabular=true
                                    --benchmark_min_time=0.1)
set_tests_properties(bench_packing bench_mechanics bench_thermal PROPERTIES LABELS bench
                     TIMEOUT 900)
abrade_use_pch(bench_packing bench_mechanics bench_thermal)
