find_package(benchmark REQUIRED)
add_executable(exorehab_bench bench_control.cpp bench_seed001.cpp)
target_link_libraries(exorehab_bench PRIVATE exorehab_core benchmark::benchmark exorehab_warnings)

# Keeps the benchmark building and running; its timings are read by hand, never asserted.
add_test(NAME bench.smoke COMMAND exorehab_bench --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES LABELS bench)

# The session recorder (db/): throughput and storage per 10 minutes of session.
add_executable(exorehab_db_bench bench_recorder.cpp)
target_link_libraries(exorehab_db_bench PRIVATE exorehab_db benchmark::benchmark exorehab_warnings)
add_test(NAME bench.db_smoke COMMAND exorehab_db_bench --benchmark_min_time=0.01)
set_tests_properties(bench.db_smoke PROPERTIES LABELS "bench;db")

# One CAN cycle over the virtual bus next to the controller step (hal/, issue 4).
add_executable(exorehab_hal_bench bench_can_cycle.cpp)
target_link_libraries(exorehab_hal_bench PRIVATE exorehab_hal benchmark::benchmark exorehab_warnings)
add_test(NAME bench.hal_smoke COMMAND exorehab_hal_bench --benchmark_min_time=0.01)
set_tests_properties(bench.hal_smoke PROPERTIES LABELS "bench;hal")

# The GUI's live plots (ui/plot, issue 11): the session page's plot work per frame.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(exorehab_plot_bench bench_plot.cpp)
target_link_libraries(exorehab_plot_bench PRIVATE exorehab_ui_plot benchmark::benchmark
  exorehab_warnings)
add_test(NAME bench.plot_smoke COMMAND exorehab_plot_bench --benchmark_min_time=0.01)
set_tests_properties(bench.plot_smoke PROPERTIES LABELS "bench;ui"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
