# Qt Test tests of ui/ on the offscreen platform (CTest label `ui`).
add_subdirectory(plot)
add_subdirectory(app)
add_subdirectory(report)
