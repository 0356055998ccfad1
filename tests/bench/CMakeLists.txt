# Benchmarks print figures; they assert nothing about speed.
add_executable(bench_packing bench_packing.cpp)
target_link_libraries(bench_packing PRIVATE abrade_core benchmark::benchmark)
add_test(NAME bench_packing COMMAND bench_packing --benchmark_counters_tabular=true)
set_tests_properties(bench_packing PROPERTIES LABELS bench TIMEOUT 900)

add_executable(bench_mechanics bench_mechanics.cpp)
target_link_libraries(bench_mechanics PRIVATE abrade_mechanics benchmark::benchmark)
add_test(NAME bench_mechanics COMMAND bench_mechanics --benchmark_counters_tabular=true
                                      --benchmark_min_time=0.5)
set_tests_properties(bench_mechanics PROPERTIES LABELS bench TIMEOUT 900)

add_executable(bench_thermal bench_thermal.cpp)
target_link_libraries(bench_thermal PRIVATE abrade_thermal benchmark::benchmark)
add_test(NAME bench_thermal COMMAND bench_thermal --benchmark_counters_tabular=true)
set_tests_properties(bench_thermal PROPERTIES LABELS bench TIMEOUT 900)
