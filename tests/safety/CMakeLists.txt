# The risk file's checker (tools/safety) on small fixture inputs, and the SOUP list of this
# very build (label safety). The traceability check itself runs after the whole suite
# (scripts/check-traceability.sh, in the README's test command), since it reads its results.
add_executable(exorehab_safety_tests
  test_safety_file.cpp
  test_test_tags.cpp
  test_ctest_results.cpp
  test_trace_check.cpp
  test_soup_check.cpp
)
target_link_libraries(exorehab_safety_tests PRIVATE exorehab_safety_check GTest::gtest_main
  exorehab_warnings)
target_compile_definitions(exorehab_safety_tests
  PRIVATE EXOREHAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(exorehab_safety_tests PROPERTIES LABELS safety)

# The tool's command line end to end on a fixture repository: its exit status and files.
add_test(NAME safety.tool_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/safety_tool_test.sh $<TARGET_FILE:exorehab-safety>
          ${CMAKE_CURRENT_BINARY_DIR}/work-tool)
set_tests_properties(safety.tool_end_to_end PROPERTIES LABELS safety)

# This build's SOUP list (build/safety/soup.md), checked against docs/safety/soup.yaml.
add_test(NAME safety.soup
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-soup.sh ${PROJECT_BINARY_DIR})
set_tests_properties(safety.soup PROPERTIES LABELS safety TIMEOUT 300)
