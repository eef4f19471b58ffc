# exorehab_ui (ui/app): the pages, their models, the main window, the translations.
add_library(exorehab_ui STATIC
  account_requests.cpp
  account_text.cpp
  accounts_dialog.cpp
  app_settings.cpp
  about_box.cpp
  app_icon.cpp
  app_menus.cpp
  approach_estimate.cpp
  audit_page.cpp
  audit_table_model.cpp
  audit_text.cpp
  audit_change_text.cpp
  audit_end_causes.cpp
  current_user.cpp
  assessment_choice.cpp
  database_reads.cpp
  database_worker.cpp
  edit_commands.cpp
  exercise_check.cpp
  exercise_editor.cpp
  exercise_table_model.cpp
  exercises_page.cpp
  drive_state_text.cpp
  estop_button.cpp
  session_banner.cpp
  first_admin_dialog.cpp
  idle_watcher.cpp
  lock_screen.cpp
  login_dialog.cpp
  login_form.cpp
  form_widgets.cpp
  history_log_loader.cpp
  history_page.cpp
  history_plots.cpp
  history_report_actions.cpp
  history_table_model.cpp
  impedance_result_card.cpp
  impedance_trend_panel.cpp
  joint_sinusoid_editor.cpp
  main_window.cpp
  manual_dialog.cpp
  role_gate.cpp
  session_controls.cpp
  session_event_list.cpp
  scroll_column.cpp
  session_clock.cpp
  session_page.cpp
  session_plots.cpp
  session_readout.cpp
  session_state_bar.cpp
  session_summary_card.cpp
  session_worker.cpp
  sign_in_flow.cpp
  subject_field_check.cpp
  subject_form_dialog.cpp
  subject_table_model.cpp
  subjects_page.cpp
  trajectory_preview.cpp
  preset_text.cpp
  translation.cpp
  units.cpp
  user_bar.cpp
  weights_history_model.cpp
  window_access.cpp
  device_page.cpp
  device_tasks.cpp
  device_homing_panel.cpp
  background_task.h
  realtime_notice.cpp
  station_check_text.cpp
  window_freeze.cpp
)
set_target_properties(exorehab_ui PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui PUBLIC ${PROJECT_SOURCE_DIR})
# History: the stored logs are read and exported on worker threads (QtConcurrent), the CSV
# through the services' one export.
find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent)
target_link_libraries(exorehab_ui
  PUBLIC Qt6::Widgets exorehab_db exorehab_services exorehab_accounts exorehab_records
    exorehab_impedance exorehab_ui_plot_widget
    exorehab_ui_report
  PRIVATE exorehab_warnings Qt6::Concurrent)

# French: resources/translations/exorehab_fr.ts, compiled by lrelease at build time and
# embedded under :/i18n (translation.cpp loads it). Refresh the .ts with lupdate (see
# resources/translations/README.md).
qt_add_translations(exorehab_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/exorehab_fr.ts
  RESOURCE_PREFIX /i18n)

# Help > About lists the build's SOUP (docs/safety/soup.yaml, the risk file's).
qt_add_resources(exorehab_ui "about" PREFIX /about BASE ${PROJECT_SOURCE_DIR}/docs/safety
  FILES ${PROJECT_SOURCE_DIR}/docs/safety/soup.yaml)
