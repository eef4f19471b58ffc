# The PDF reports (ui/report) over recorded sessions, read back with poppler-utils.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Test)
add_executable(exorehab_ui_report_tests test_reports.cpp report_fixture.cpp)
set_target_properties(exorehab_ui_report_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_report_tests PRIVATE exorehab_ui_report exorehab_services
  Qt6::Test exorehab_warnings)
add_test(NAME ui.report COMMAND exorehab_ui_report_tests)
set_tests_properties(ui.report PROPERTIES LABELS "ui;report" TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The joint impedance pages (issue 21): the progress report's trends, an assessment's page.
add_executable(exorehab_ui_impedance_report_tests test_impedance_reports.cpp report_fixture.cpp)
set_target_properties(exorehab_ui_impedance_report_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_impedance_report_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(exorehab_ui_impedance_report_tests PRIVATE exorehab_ui_report
  exorehab_services Qt6::Test exorehab_warnings)
add_test(NAME ui.impedance_report COMMAND exorehab_ui_impedance_report_tests)
set_tests_properties(ui.impedance_report PROPERTIES LABELS "ui;report" TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")
