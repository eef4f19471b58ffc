find_package(benchmark REQUIRED)
add_executable(exorehab_bench bench_control.cpp bench_seed001.cpp bench_session.cpp)
target_link_libraries(exorehab_bench PRIVATE exorehab_services benchmark::benchmark exorehab_warnings)

# Keeps the benchmark building and running; its timings are read by hand, never asserted.
add_test(NAME bench.smoke COMMAND exorehab_bench --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES LABELS bench)

# The session recorder (db/): throughput and storage per 10 minutes of session; the chunk
# layouts side by side (size, encode and decode rates, what each encoding step buys).
add_executable(exorehab_db_bench bench_recorder.cpp bench_telemetry_codec.cpp)
target_link_libraries(exorehab_db_bench PRIVATE exorehab_services exorehab_pg_test_server
  benchmark::benchmark exorehab_warnings)
target_compile_definitions(exorehab_db_bench PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
add_test(NAME bench.db_smoke COMMAND exorehab_db_bench --benchmark_min_time=0.01)
set_tests_properties(bench.db_smoke PROPERTIES LABELS "bench;db")

# One CAN cycle over the virtual bus next to the controller step (hal/, issue 4).
add_executable(exorehab_hal_bench bench_can_cycle.cpp)
target_link_libraries(exorehab_hal_bench PRIVATE exorehab_hal benchmark::benchmark exorehab_warnings)
add_test(NAME bench.hal_smoke COMMAND exorehab_hal_bench --benchmark_min_time=0.01)
set_tests_properties(bench.hal_smoke PROPERTIES LABELS "bench;hal")

# Does the GUI disturb the real-time loop? The same paced session headless and with the
# Session page's live plots, in one run (60 s each by default; read by hand, never asserted):
#   build/tests/bench/exorehab_gui_impact --seconds 60 --json gui-impact.json
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(exorehab_gui_impact gui_impact.cpp)
target_link_libraries(exorehab_gui_impact PRIVATE exorehab_ui exorehab_services Qt6::Widgets
  exorehab_warnings)

# The GUI's live plots (ui/plot, issue 11): the session page's plot work per frame.
add_executable(exorehab_plot_bench bench_plot.cpp)
target_link_libraries(exorehab_plot_bench PRIVATE exorehab_ui exorehab_ui_plot_widget
  benchmark::benchmark exorehab_warnings)
add_test(NAME bench.plot_smoke COMMAND exorehab_plot_bench --benchmark_min_time=0.01)
set_tests_properties(bench.plot_smoke PROPERTIES LABELS "bench;ui"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The PDF reports (ui/report, issue 12): a 10-minute session's report, load and render.
#   build/tests/bench/exorehab_report_bench --benchmark_min_time=2
add_executable(exorehab_report_bench bench_report.cpp)
target_link_libraries(exorehab_report_bench PRIVATE exorehab_ui_report exorehab_services
  exorehab_pg_test_server benchmark::benchmark exorehab_warnings)
add_test(NAME bench.report_smoke COMMAND exorehab_report_bench --benchmark_min_time=0.01)
set_tests_properties(bench.report_smoke PROPERTIES LABELS "bench;ui;report" TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The Session page's live plots' resident memory over a 30-minute session, and Start's time
# (read by hand, never asserted):
#   build/tests/bench/exorehab_plot_memory --minutes 30
add_executable(exorehab_plot_memory plot_memory.cpp)
target_link_libraries(exorehab_plot_memory PRIVATE exorehab_ui Qt6::Widgets exorehab_warnings)

# Accounts and the audit trail (issue 20): ms per login at the chosen Argon2id cost, the
# audit trail's time and bytes per event.
#   build/tests/bench/exorehab_accounts_bench --benchmark_min_time=2
add_executable(exorehab_accounts_bench bench_accounts.cpp)
target_link_libraries(exorehab_accounts_bench PRIVATE exorehab_accounts benchmark::benchmark
  exorehab_warnings)
add_test(NAME bench.accounts_smoke COMMAND exorehab_accounts_bench --benchmark_min_time=0.01)
set_tests_properties(bench.accounts_smoke PROPERTIES LABELS "bench;db")
# The impedance fit of a 10-minute assessment's log (services/estimate, issue 21; under 1 s):
#   build/tests/bench/exorehab_estimate_bench --benchmark_repetitions=5
add_executable(exorehab_estimate_bench bench_impedance_fit.cpp)
target_link_libraries(exorehab_estimate_bench PRIVATE exorehab_estimate benchmark::benchmark
  exorehab_warnings)
add_test(NAME bench.estimate_smoke COMMAND exorehab_estimate_bench --benchmark_min_time=0.01)
set_tests_properties(bench.estimate_smoke PROPERTIES LABELS "bench;services" TIMEOUT 300)

# The assessment's accuracy over seeds (issue 21): truth against estimate per seed, the 95 %
# intervals' coverage and the MDC95 from the repeats (read by hand, never asserted):
#   build/tests/bench/exorehab_assess_study --seeds 20 --subject issue
add_executable(exorehab_assess_study assess_study.cpp)
target_link_libraries(exorehab_assess_study PRIVATE exorehab_estimate CLI11::CLI11 exorehab_warnings)

# The arm's hold (issue 27): peak tracking error from enable to the end, per controller and
# subject, cold and warm, with and without the hold, and a subject 30 % off the tables (read by
# hand, never asserted):
#   build/tests/bench/exorehab_hold_figures --duration 40
add_executable(exorehab_hold_figures hold_figures.cpp)
target_link_libraries(exorehab_hold_figures PRIVATE exorehab_services exorehab_warnings)
target_compile_definitions(exorehab_hold_figures PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
