# exorehab_ui_plot: the plot component (QPainter; paints into any QPainter: screen, QImage, PDF).
add_library(exorehab_ui_plot STATIC
  axis_range.cpp
  bucket_history.cpp
  plot_canvas.cpp
  plot_canvas_layers.cpp
  sample_ring.cpp
  series_data.cpp
  time_window.cpp)
set_target_properties(exorehab_ui_plot PROPERTIES AUTOMOC ON)
target_include_directories(exorehab_ui_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_ui_plot PUBLIC Qt6::Gui PRIVATE exorehab_warnings)

# exorehab_ui_plot_widget: the plot as an on-screen QWidget (the GUI only; the CLI's PDF
# reports need Qt Gui, not Widgets).
add_library(exorehab_ui_plot_widget STATIC plot_widget.cpp)
set_target_properties(exorehab_ui_plot_widget PROPERTIES AUTOMOC ON)
target_link_libraries(exorehab_ui_plot_widget PUBLIC exorehab_ui_plot Qt6::Widgets
  PRIVATE exorehab_warnings)
