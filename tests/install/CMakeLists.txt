# The installed application (label install): `cmake --install` into a DESTDIR, and the .deb
# that cpack builds (dpkg-dev for dpkg-shlibdeps), each run away from the source and build trees.
foreach(case IN ITEMS destdir deb)
  add_test(NAME install.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${case} ${CMAKE_COMMAND}
      ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.${case} PROPERTIES LABELS install TIMEOUT 300)
endforeach()

# Where the resources are found, from an executable's location.
add_executable(exorehab_resource_paths_tests test_resource_paths.cpp)
target_link_libraries(exorehab_resource_paths_tests PRIVATE exorehab_services GTest::gtest_main
  exorehab_warnings)
gtest_discover_tests(exorehab_resource_paths_tests PROPERTIES LABELS install)
add_dependencies(exorehab_resource_paths_tests exorehab_build_tree_resources)
