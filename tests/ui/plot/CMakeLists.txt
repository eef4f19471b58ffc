# Qt Test tests of ui/plot, on the offscreen platform.
# Imported targets are directory-scoped: ui/ found Qt, tests/ must find it again.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Test)

add_executable(exorehab_ui_plot_tests
  main.cpp
  test_axes.cpp
  test_canvas.cpp
  test_layer_cache.cpp
  test_pdf.cpp
  test_reduction.cpp
  test_rings.cpp
  test_widget.cpp)
set_target_properties(exorehab_ui_plot_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_plot_tests PRIVATE exorehab_ui_plot_widget Qt6::Test exorehab_warnings)
add_test(NAME ui.plot COMMAND exorehab_ui_plot_tests)
set_tests_properties(ui.plot PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Feeding and reducing allocate nothing once built (its own executable: it replaces new).
add_executable(exorehab_ui_plot_alloc_tests test_allocation.cpp)
set_target_properties(exorehab_ui_plot_alloc_tests PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_plot_alloc_tests PRIVATE exorehab_ui_plot exorehab_alloc_counter
  Qt6::Test exorehab_warnings)
add_test(NAME ui.plot_alloc COMMAND exorehab_ui_plot_alloc_tests)
set_tests_properties(ui.plot_alloc PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
