cmake_minimum_required(VERSION 3.25)
project(ExoRehab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EXOREHAB_BUILD_TESTS "Build the unit tests and benchmarks" ON)
option(EXOREHAB_WERROR "Treat warnings as errors" ON)

# One warning set for every target of ours (not for third-party headers).
add_library(exorehab_warnings INTERFACE)
target_compile_options(exorehab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor -Woverloaded-virtual)
if(EXOREHAB_WERROR)
  target_compile_options(exorehab_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(EXOREHAB_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

add_subdirectory(core)
add_subdirectory(hal)
add_subdirectory(db)
add_subdirectory(services)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(tools)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ExoRehabInstall)
include(ExoRehabPackage)

if(EXOREHAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
