# exorehab_ui (ui/app): the pages, their models, the main window, the translations; a folder
# per page, and common/ for what they share.
add_library(exorehab_ui STATIC
  # common/: what every page uses: the context, the database worker, edits, form widgets
  common/background_task.h
  common/database_reads.cpp
  common/database_worker.cpp
  common/server_changes.cpp
  common/edit_commands.cpp
  common/form_widgets.cpp
  common/scroll_column.cpp
  common/units.cpp
  # window/: the main window, its menus, settings and translation
  window/about_box.cpp
  window/app_icon.cpp
  window/app_menus.cpp
  window/app_settings.cpp
  window/main_window.cpp
  window/server_status.cpp
  window/pending_rescue_import.cpp
  window/manual_dialog.cpp
  window/translation.cpp
  window/window_access.cpp
  # accounts/: logins, the lock screen, the accounts dialog
  accounts/account_requests.cpp
  accounts/account_text.cpp
  accounts/accounts_dialog.cpp
  accounts/current_user.cpp
  accounts/first_admin_dialog.cpp
  accounts/idle_watcher.cpp
  accounts/lock_screen.cpp
  accounts/login_dialog.cpp
  accounts/login_form.cpp
  accounts/role_gate.cpp
  accounts/sign_in_flow.cpp
  accounts/user_bar.cpp
  # audit/: the Audit page and its words
  audit/audit_change_text.cpp
  audit/audit_end_causes.cpp
  audit/audit_page.cpp
  audit/audit_table_model.cpp
  audit/audit_text.cpp
  # subjects/: the Subjects page and its form
  subjects/subject_field_check.cpp
  subjects/subject_form_dialog.cpp
  subjects/subject_table_model.cpp
  subjects/subjects_page.cpp
  subjects/weights_history_model.cpp
  # exercises/: the Exercises page and its editor
  exercises/exercise_check.cpp
  exercises/exercise_editor.cpp
  exercises/exercise_table_model.cpp
  exercises/exercises_page.cpp
  exercises/joint_sinusoid_editor.cpp
  exercises/preset_text.cpp
  exercises/trajectory_preview.cpp
  # session/: the Session page: controls, state bar, live plots, the worker
  session/approach_estimate.cpp
  session/assessment_choice.cpp
  session/drive_state_text.cpp
  session/estop_button.cpp
  session/realtime_notice.cpp
  session/server_notice.cpp
  session/session_banner.cpp
  session/session_clock.cpp
  session/session_controls.cpp
  session/session_event_list.cpp
  session/session_page.cpp
  session/session_plots.cpp
  session/session_readout.cpp
  session/session_state_bar.cpp
  session/session_summary_card.cpp
  session/session_worker.cpp
  session/window_freeze.cpp
  # history/: the History page: the stored sessions, their plots and reports
  history/history_log_loader.cpp
  history/history_page.cpp
  history/history_plots.cpp
  history/history_report_actions.cpp
  history/history_table_model.cpp
  # device/: the Device page: homing and the station check
  device/device_homing_panel.cpp
  device/device_page.cpp
  device/device_tasks.cpp
  device/station_check_text.cpp
  # impedance/: the patient's joint impedance: the assessment's card and its trend
  impedance/impedance_result_card.cpp
  impedance/impedance_trend_panel.cpp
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
