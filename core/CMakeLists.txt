find_package(ZLIB REQUIRED)

# The control core: models, controllers, simulator, exercises, metrics. No Qt, no YAML.
add_library(exorehab_core STATIC
  model/body_segments.cpp
  model/plant_params.cpp
  model/arm_dynamics.cpp
  sim/sensor_model.cpp
  sim/simulator.cpp
  sim/closed_loop.cpp
  exercise/exercise.cpp
  control/learned_state_blob.cpp
  control/nn_itsm_params.cpp
  control/nn_itsm_networks.cpp
  control/nn_itsm_controller.cpp
  metrics/tracking_metrics.cpp
  io/csv_file.cpp
  io/telemetry_csv.cpp
  io/measurement_csv.cpp
  runtime/session_types.cpp
)
target_include_directories(exorehab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE ZLIB::ZLIB exorehab_warnings)

# YAML configuration files (controller, plant, exercises) into core types.
add_library(exorehab_config STATIC
  config/yaml_fields.cpp
  config/run_config.cpp
  config/exercise_file.cpp
  config/controller_factory.cpp
)
target_link_libraries(exorehab_config PUBLIC exorehab_core yaml-cpp PRIVATE exorehab_warnings)
