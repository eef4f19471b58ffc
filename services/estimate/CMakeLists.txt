# exorehab_estimate: the patient's joint impedance fitted from a recorded log (issue 21). The
# pure numerics (the Savitzky-Golay filter, least squares) are in core/estimate.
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
