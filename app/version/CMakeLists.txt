# exorehab_version: the package version and the commit the build was made from, for
# --version on both programs and the GUI's About box (build/generated/app/version/build_version.h).
set(version_header "${CMAKE_BINARY_DIR}/generated/app/version/build_version.h")
add_custom_target(exorehab_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${version_header} -P ${PROJECT_SOURCE_DIR}/cmake/write_version_header.cmake
  BYPRODUCTS ${version_header}
  COMMENT "The build's version and commit")
add_library(exorehab_version STATIC version_text.cpp)
add_dependencies(exorehab_version exorehab_version_header)
target_include_directories(exorehab_version PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(exorehab_version PRIVATE exorehab_warnings)
