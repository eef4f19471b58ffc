find_package(ZLIB REQUIRED)

# The control core: models, controllers, simulator, exercises, metrics. No Qt, no YAML.
add_library(exorehab_core STATIC
  model/body_segments.cpp
  model/plant_params.cpp
  model/arm_dynamics.cpp
  model/subject_impedance.cpp
  exercise/assessment_protocol.cpp
  exercise/end_feel_watch.cpp
  exercise/assessment_plan_v1.cpp
  estimate/smooth_derivative.cpp
  estimate/least_squares.cpp
  control/assessment_pd_controller.cpp
  sim/sensor_model.cpp
  sim/simulator.cpp
  exercise/exercise.cpp
  exercise/quintic_move.cpp
  control/learned_state_blob.cpp
  control/nn_itsm_params.cpp
  control/nn_itsm_networks.cpp
  control/nn_itsm_controller.cpp
  metrics/tracking_metrics.cpp
  metrics/event_clock.cpp
  metrics/exercise_clock_replay.cpp
  io/csv_file.cpp
  io/telemetry_csv.cpp
  io/measurement_csv.cpp
  runtime/session_types.cpp
  runtime/timing_stats.cpp
  runtime/loop_pacer.cpp
  runtime/realtime_setup.cpp
  runtime/session_trajectory.cpp
  runtime/approach.cpp
  runtime/arm_hold.cpp
  runtime/device_loop.cpp
  runtime/direction_probe.cpp
  runtime/gravity_check.cpp
  runtime/control_timing.cpp
  runtime/session_params.cpp
  runtime/safety_supervisor.cpp
  runtime/session_loop.cpp
  runtime/session_loop_start.cpp
  runtime/session_loop_enable.cpp
  runtime/session_loop_window.cpp
  runtime/memory_lock.cpp
  runtime/realtime_grant.cpp
  runtime/loop_thread_setup.cpp
  runtime/bare_loop.cpp
  runtime/session_runner.cpp
  runtime/log_setup.cpp
  io/app_paths.cpp
)
target_include_directories(exorehab_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(exorehab_core PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog Threads::Threads
  PRIVATE ZLIB::ZLIB exorehab_warnings)

# YAML configuration files (controller, plant, exercises) into core types.
add_library(exorehab_config STATIC
  config/yaml_fields.cpp
  config/run_config.cpp
  config/exercise_file.cpp
  config/controller_factory.cpp
  config/session_config.cpp
  config/subject_file.cpp
)
target_link_libraries(exorehab_config PUBLIC exorehab_core yaml-cpp PRIVATE exorehab_warnings)

# The seed-001 controllers (Berghuis-Ortega-Nijmeijer, Slotine-Li, PD + gravity), the
# plants they run on and their linear-in-parameters models.
target_sources(exorehab_core PRIVATE
  model/payload_arm.cpp
  model/exo_regressor.cpp
  model/payload_arm_regressor.cpp
  model/plant_choice.cpp
  exercise/line_trajectory.cpp
  control/model_based_params.cpp
  control/learned_parameters.cpp
  control/berghuis_controller.cpp
  control/slotine_li_controller.cpp
  control/pd_gravity_controller.cpp
  control/gain_conditions.cpp
  metrics/parameter_drift.cpp
)
