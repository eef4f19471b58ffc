add_subdirectory(version)
add_subdirectory(cli)
add_subdirectory(gui)
