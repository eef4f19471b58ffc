# What `cmake --install` puts where (FHS), and the build tree's copy of the same resources.
# The executables find their resources at run time from their own location
# (services/session/resource_paths.h): <prefix>/bin/x -> <prefix>/share/exorehab. Hence bin/
# and share/ here, not GNUInstallDirs' overridable folders.
#
# The translations are not installed: lrelease's .qm files are compiled into `exorehab`
# (qt_add_translations in ui/app/CMakeLists.txt, :/i18n).

set(EXOREHAB_DATA_DESTINATION share/exorehab)
file(GLOB EXOREHAB_CONFIG_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/config/*.yaml)
file(GLOB EXOREHAB_EXERCISE_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/resources/exercises/*.yaml)

install(TARGETS exorehab exorehab-cli RUNTIME DESTINATION bin)
install(FILES ${EXOREHAB_CONFIG_FILES} DESTINATION ${EXOREHAB_DATA_DESTINATION}/config)
install(FILES ${EXOREHAB_EXERCISE_FILES} DESTINATION ${EXOREHAB_DATA_DESTINATION}/exercises)
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/exorehab.desktop
  DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/exorehab.svg
  DESTINATION share/icons/hicolor/scalable/apps)
# Help > Therapist's manual opens it (ui/app/window/manual_dialog.h).
install(FILES ${PROJECT_SOURCE_DIR}/docs/manual/therapist-manual.md DESTINATION share/doc/exorehab)
# Real-time privileges for the `exorehab` group (issue 27): the .deb's postinst makes the
# group; pam_limits applies the rule at login. An absolute destination: /etc, not <prefix>/etc.
install(FILES ${PROJECT_SOURCE_DIR}/resources/realtime/95-exorehab.conf
  DESTINATION /etc/security/limits.d)

# The build tree: the same layout under <build>/share/exorehab, marked as the build's, so that
# ./build/app/cli/exorehab-cli (and the tests) find it as an installed one finds its own.
set(EXOREHAB_BUILD_DATA_DIR ${PROJECT_BINARY_DIR}/${EXOREHAB_DATA_DESTINATION})
set(EXOREHAB_BUILD_DATA_FILES ${EXOREHAB_BUILD_DATA_DIR}/.build-tree)
add_custom_command(OUTPUT ${EXOREHAB_BUILD_DATA_DIR}/.build-tree
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EXOREHAB_BUILD_DATA_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${EXOREHAB_BUILD_DATA_DIR}/.build-tree
  COMMENT "Marking build/share/exorehab as the build tree's resources" VERBATIM)
foreach(src IN LISTS EXOREHAB_CONFIG_FILES EXOREHAB_EXERCISE_FILES)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/resources ${src})
  set(out ${EXOREHAB_BUILD_DATA_DIR}/${rel})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${out}
    DEPENDS ${src} COMMENT "Copying resources/${rel} into the build tree" VERBATIM)
  list(APPEND EXOREHAB_BUILD_DATA_FILES ${out})
endforeach()
set(manual_out ${PROJECT_BINARY_DIR}/share/doc/exorehab/therapist-manual.md)
add_custom_command(OUTPUT ${manual_out}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/docs/manual/therapist-manual.md
          ${manual_out}
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/manual/therapist-manual.md
  COMMENT "Copying the therapist's manual into the build tree" VERBATIM)
list(APPEND EXOREHAB_BUILD_DATA_FILES ${manual_out})
add_custom_target(exorehab_build_tree_resources ALL DEPENDS ${EXOREHAB_BUILD_DATA_FILES})
add_dependencies(exorehab exorehab_build_tree_resources)
add_dependencies(exorehab-cli exorehab_build_tree_resources)
