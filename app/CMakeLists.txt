add_subdirectory(services)
add_subdirectory(cli)
