find_package(GTest REQUIRED)
include(GoogleTest)

# Replaces the global operator new to count allocations: link it only into the
# executables that prove a real-time path allocates nothing.
add_library(exorehab_alloc_counter STATIC support/allocation_counter.cpp)
target_include_directories(exorehab_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_alloc_counter PRIVATE exorehab_warnings)

# A PostgreSQL server of the tests' own (initdb and pg_ctl in a temporary folder): the
# server tests, CTest label `server`.
add_library(exorehab_pg_test_server STATIC support/postgres_server.cpp)
target_include_directories(exorehab_pg_test_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_pg_test_server PUBLIC exorehab_db PRIVATE exorehab_warnings)

add_subdirectory(core)
add_subdirectory(hal)
add_subdirectory(db)
add_subdirectory(services)
add_subdirectory(cli)
add_subdirectory(ui)
add_subdirectory(bench)
add_subdirectory(vm)
add_subdirectory(format)
add_subdirectory(install)
add_subdirectory(safety)
