find_package(benchmark REQUIRED)
add_executable(exorehab_bench bench_control.cpp)
target_link_libraries(exorehab_bench PRIVATE exorehab_core benchmark::benchmark exorehab_warnings)

# Keeps the benchmark building and running; its timings are read by hand, never asserted.
add_test(NAME bench.smoke COMMAND exorehab_bench --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES LABELS bench)
