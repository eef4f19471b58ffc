# Every tracked C++ file is formatted with the tree's .clang-format (clang-format-14).
add_test(NAME format.clang_format
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format.clang_format PROPERTIES LABELS format)
