# exorehab_ui_report: the PDF reports drawn (QPdfWriter + QPainter, the plots of ui/plot) from
# the Qt-free data of services/report. Linked by
# the GUI (History page) and the CLI (`exorehab-cli report`); needs Qt Gui, no widgets shown.
find_package(yaml-cpp REQUIRED)
add_library(exorehab_ui_report STATIC
  event_clock_text.cpp
  event_text.cpp
  impedance_report_pages.cpp
  impedance_text.cpp
  impedance_trend_plot.cpp
  progress_report.cpp
  report_document.cpp
  report_flow.cpp
  report_format.cpp
  session_plot_set.cpp
  session_report.cpp
  session_report_tables.cpp
  session_text.cpp
  controller_text.cpp
  text_table.cpp
  trend_plot.cpp)
target_include_directories(exorehab_ui_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_ui_report
  PUBLIC exorehab_ui_plot exorehab_report_data exorehab_db nlohmann_json::nlohmann_json
  PRIVATE exorehab_services exorehab_warnings yaml-cpp fmt::fmt)
