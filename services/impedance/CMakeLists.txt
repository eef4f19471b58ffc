# The patient's joint impedance, in one folder (issue 31): exorehab_estimate fits it from a
# recorded log (issue 21); the pure numerics (the Savitzky-Golay filter, least squares) are in
# core/estimate.
add_library(exorehab_estimate STATIC
  motion_log.cpp
  range_at_torque.cpp
  impedance_samples.cpp
  joint_fit.cpp
  catch_angle.cpp
  impedance_estimate.cpp
  impedance_json.cpp
  not_fitted_text.cpp
  run_estimate.cpp)
target_include_directories(exorehab_estimate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_estimate
  PUBLIC exorehab_services exorehab_core nlohmann_json::nlohmann_json
  PRIVATE exorehab_warnings fmt::fmt)

# exorehab_impedance: the patient's joint impedance of recorded sessions (issue 21): estimated
# and stored at a session's end, fitted again from a stored session, an assessment of a
# stored subject, and the session report's page data. Above the estimator.
find_package(yaml-cpp REQUIRED)
add_library(exorehab_impedance STATIC
  impedance_record.cpp
  recorded_run.cpp
  session_impedance.cpp
  stored_assessment.cpp)
target_include_directories(exorehab_impedance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_impedance
  PUBLIC exorehab_estimate exorehab_services exorehab_records exorehab_db
  PRIVATE exorehab_warnings yaml-cpp fmt::fmt)
