# Qt Test tests of ui/app on the offscreen platform, over a real database file in a
# temporary HOME (CTest label `ui`).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Test)
add_executable(exorehab_ui_app_tests
  main.cpp
  ui_app_tests.h
  ui_app_fixture.cpp
  test_subjects_page.cpp
  test_exercises_page.cpp
  test_main_window.cpp
  test_history_page.cpp
  test_edit_path.cpp
  test_views.cpp
)
set_target_properties(exorehab_ui_app_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_app_tests PRIVATE exorehab_ui exorehab_services Qt6::Test
  exorehab_warnings)
add_test(NAME ui.app COMMAND exorehab_ui_app_tests)
set_tests_properties(ui.app PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The Session page: real paced sessions on the simulator (seconds each), its own executable.
add_executable(exorehab_ui_session_tests test_session_page.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_session_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_session_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_session_tests PRIVATE exorehab_ui Qt6::Test exorehab_warnings)
add_test(NAME ui.session_page COMMAND exorehab_ui_session_tests)
set_tests_properties(ui.session_page PROPERTIES LABELS ui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The Device page's homing and the sessions on the emulated bench it homed (paced: tens of
# seconds each), its own executable.
add_executable(exorehab_ui_device_tests test_device_page.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_device_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_device_tests PRIVATE exorehab_ui Qt6::Test exorehab_warnings)
add_test(NAME ui.device_page COMMAND exorehab_ui_device_tests)
set_tests_properties(ui.device_page PROPERTIES LABELS ui TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The window fits 1366x768 and 1280x800 screens in every state of a session and an assessment,
# the emergency stop always on it (issue 30): the guard of later work on the Session page.
add_executable(exorehab_ui_window_fits_tests test_window_fits.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_window_fits_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_window_fits_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_window_fits_tests PRIVATE exorehab_ui Qt6::Test
  exorehab_warnings)
add_test(NAME ui.window_fits COMMAND exorehab_ui_window_fits_tests)
set_tests_properties(ui.window_fits PROPERTIES LABELS ui TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# Accounts in the GUI: first start, login, roles, the lock screen, the Audit page.
add_executable(exorehab_ui_account_tests test_accounts.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_account_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_account_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_account_tests PRIVATE exorehab_ui Qt6::Test exorehab_warnings)
add_test(NAME ui.accounts COMMAND exorehab_ui_account_tests)
set_tests_properties(ui.accounts PROPERTIES LABELS ui TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The lock screen over a running session, and a session in the Audit page (paced sessions).
add_executable(exorehab_ui_session_lock_tests test_session_lock.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_session_lock_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_session_lock_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_session_lock_tests PRIVATE exorehab_ui Qt6::Test
  exorehab_warnings)
add_test(NAME ui.session_lock COMMAND exorehab_ui_session_lock_tests)
set_tests_properties(ui.session_lock PROPERTIES LABELS ui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The words of events, session ends, drive states and times, in English and French.
add_executable(exorehab_ui_wording_tests test_event_wording.cpp)
set_target_properties(exorehab_ui_wording_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_wording_tests PRIVATE exorehab_ui Qt6::Test exorehab_warnings)
add_test(NAME ui.event_wording COMMAND exorehab_ui_wording_tests)
set_tests_properties(ui.event_wording PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# Why a joint was not fitted, and why a session's impedance was not estimated, in both
# languages (after issue 21).
add_executable(exorehab_ui_impedance_wording_tests test_impedance_wording.cpp)
set_target_properties(exorehab_ui_impedance_wording_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_impedance_wording_tests PRIVATE exorehab_ui Qt6::Test
  exorehab_warnings)
add_test(NAME ui.impedance_wording COMMAND exorehab_ui_impedance_wording_tests)
set_tests_properties(ui.impedance_wording PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# What the session's summary says of a session that went on through a lost clinic server
# (issue 28 item 5), in English and French.
add_executable(exorehab_ui_server_loss_wording_tests test_server_loss_wording.cpp)
set_target_properties(exorehab_ui_server_loss_wording_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_server_loss_wording_tests PRIVATE exorehab_ui Qt6::Test
  exorehab_warnings)
add_test(NAME ui.server_loss_wording COMMAND exorehab_ui_server_loss_wording_tests)
set_tests_properties(ui.server_loss_wording PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The Audit page's "what changed" and the account refusals, in English and French.
add_executable(exorehab_ui_audit_wording_tests test_audit_wording.cpp)
set_target_properties(exorehab_ui_audit_wording_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_audit_wording_tests PRIVATE exorehab_ui Qt6::Test
  exorehab_warnings)
add_test(NAME ui.audit_wording COMMAND exorehab_ui_audit_wording_tests)
set_tests_properties(ui.audit_wording PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# Every page and the PDF reports in French: no English word from a kept list, no cut header.
add_executable(exorehab_ui_french_tests test_french_words.cpp ui_app_fixture.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../report/report_fixture.cpp)
set_target_properties(exorehab_ui_french_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_french_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../report)
target_link_libraries(exorehab_ui_french_tests PRIVATE exorehab_ui exorehab_services Qt6::Test
  exorehab_warnings)
add_test(NAME ui.french_words COMMAND exorehab_ui_french_tests)
set_tests_properties(ui.french_words PROPERTIES LABELS ui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The Session page's state bar, clock and plots fed by hand: no session, no database.
add_executable(exorehab_ui_live_parts_tests test_live_parts.cpp)
set_target_properties(exorehab_ui_live_parts_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_live_parts_tests PRIVATE exorehab_ui Qt6::Test
  exorehab_warnings)
add_test(NAME ui.live_parts COMMAND exorehab_ui_live_parts_tests)
set_tests_properties(ui.live_parts PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# The executable's command line: --help, no display, a bad option, a bad idle time.
foreach(case IN ITEMS help no_display installed_hints version bad_option bad_idle_lock
  bad_window_freeze remembers_db remembers_station)
  add_test(NAME ui.gui_cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_cli_test.sh ${case} $<TARGET_FILE:exorehab>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(ui.gui_cli.${case} PROPERTIES LABELS "ui;cli")
endforeach()

# Not a test: saves each page as PNG to look at (xvfb-run ... OUTDIR [en|fr]).
add_executable(exorehab_ui_screenshots screenshot_tool.cpp screenshot_sessions.cpp
  ui_app_fixture.cpp)
set_target_properties(exorehab_ui_screenshots PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_screenshots PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(exorehab_ui_screenshots PRIVATE exorehab_ui Qt6::Test exorehab_warnings)

# Not a test: the Session page mid-session as PNG (xvfb-run ... OUT.png [SECONDS]).
add_executable(exorehab_ui_session_screenshot session_screenshot.cpp ui_app_fixture.cpp)
target_include_directories(exorehab_ui_session_screenshot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_session_screenshot PRIVATE exorehab_ui Qt6::Test exorehab_warnings)

# The joint impedance on the Subjects page (issue 21): the trend and its MDC band.
add_executable(exorehab_ui_impedance_tests test_impedance_trend.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_impedance_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_impedance_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(exorehab_ui_impedance_tests PRIVATE exorehab_ui Qt6::Test exorehab_warnings)
add_test(NAME ui.impedance COMMAND exorehab_ui_impedance_tests)
set_tests_properties(ui.impedance PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")

# Live updates between stations on the tests' own PostgreSQL server (issue 28, item 4): a
# second process's subject on the Subjects page within 1 s, the pages re-read after the
# server restarts. Skipped (said why) without the server's programs.
add_executable(exorehab_ui_live_updates_tests test_live_updates.cpp ui_app_fixture.cpp)
set_target_properties(exorehab_ui_live_updates_tests PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_live_updates_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exorehab_ui_live_updates_tests PRIVATE exorehab_ui exorehab_services
  exorehab_pg_test_server Qt6::Test exorehab_warnings)
target_compile_definitions(exorehab_ui_live_updates_tests PRIVATE
  EXOREHAB_CLI="$<TARGET_FILE:exorehab-cli>")
add_dependencies(exorehab_ui_live_updates_tests exorehab-cli)
add_test(NAME ui.live_updates COMMAND exorehab_ui_live_updates_tests)
set_tests_properties(ui.live_updates PROPERTIES LABELS "ui;server" TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=C.UTF-8;LC_ALL=C.UTF-8")
