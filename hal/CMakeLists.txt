# Hardware abstraction: the ExoHardware interface and its backends. No Qt.
add_library(exorehab_hal STATIC
  simulated_exo.cpp
)
target_link_libraries(exorehab_hal PUBLIC exorehab_core PRIVATE exorehab_warnings)
