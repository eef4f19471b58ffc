# `exorehab`: the Qt 6 Widgets GUI (build/app/gui/exorehab).
# Qt's imported targets are per directory: find them here too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(exorehab main.cpp gui_options.cpp)
target_include_directories(exorehab PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab PRIVATE exorehab_ui exorehab_version exorehab_warnings)
