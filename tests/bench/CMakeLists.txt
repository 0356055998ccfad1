# Benchmarks print figures; they assert nothing about speed.
add_executable(bench_packing bench_packing.cpp)
target_link_libraries(bench_packing PRIVATE abrade_core benchmark::benchmark)
add_test(NAME bench_packing COMMAND bench_packing --benchmark_counters_tabular=true)
set_tests_properties(bench_packing PROPERTIES LABELS bench TIMEOUT 900)
