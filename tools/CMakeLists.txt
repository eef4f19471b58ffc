# Tools the build uses on itself; nothing here is installed or linked into the programs.
add_subdirectory(safety)
