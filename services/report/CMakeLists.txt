# exorehab_report_data: what the reports and History show of a stored session, read from
# the database and reduced (loaders, the log's digest, the plotted series). Qt-free: the PDF
# drawing in ui/report and the GUI's History page both use it.
find_package(yaml-cpp REQUIRED)
add_library(exorehab_report_data STATIC
  progress_report_data.cpp
  session_log_digest.cpp
  session_report_data.cpp
  session_series.cpp
  minimal_detectable_change.cpp
  impedance_trend.cpp)
target_include_directories(exorehab_report_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_report_data
  PUBLIC exorehab_db exorehab_core nlohmann_json::nlohmann_json
  PRIVATE exorehab_impedance exorehab_warnings yaml-cpp fmt::fmt)
