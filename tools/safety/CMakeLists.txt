# The risk file's checker (docs/safety/): the traceability matrix from the tests' tags and
# the ctest run's results, and the SOUP list from the build's facts. Run by
# scripts/check-traceability.sh and scripts/check-soup.sh; not installed.
add_library(exorehab_safety_check STATIC
  safety_file_loader.cpp
  safety_file_check.cpp
  test_tags.cpp
  ctest_inventory.cpp
  ctest_results.cpp
  trace_check.cpp
  trace_matrix.cpp
  soup_table.cpp
  soup_facts.cpp
  soup_check.cpp
  soup_report.cpp
)
target_include_directories(exorehab_safety_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_safety_check PUBLIC yaml-cpp PRIVATE nlohmann_json::nlohmann_json
  exorehab_warnings)

add_executable(exorehab-safety main.cpp)
target_link_libraries(exorehab-safety PRIVATE exorehab_safety_check CLI11::CLI11 exorehab_warnings)
