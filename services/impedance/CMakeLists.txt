# exorehab_impedance: the patient's joint impedance of recorded sessions (issue 21): estimated
# and stored at a session's end, fitted again from a stored session, an assessment of a
# stored subject, and the session report's page data. Above the estimator (services/estimate).
find_package(yaml-cpp REQUIRED)
add_library(exorehab_impedance STATIC
  impedance_record.cpp
  recorded_run.cpp
  session_impedance.cpp
  stored_assessment.cpp)
target_include_directories(exorehab_impedance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_impedance
  PUBLIC exorehab_estimate exorehab_services exorehab_db
  PRIVATE exorehab_warnings yaml-cpp fmt::fmt)
