add_subdirectory(services)
add_subdirectory(cli)
add_subdirectory(gui)
