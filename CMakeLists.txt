cmake_minimum_required(VERSION 3.25)
project(foothold VERSION 0.1.0 LANGUAGES CXX)

# Contact-rich planning service: see README.md and ../shared/DESIGN.md.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(FOOTHOLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOOTHOLD_BUILD_TESTS "Build unit and integration tests" ON)
option(FOOTHOLD_BUILD_BENCHMARKS "Build Google Benchmark targets in tests/bench" ON)
# libFuzzer targets (tests/fuzz): clang only, with ASan and UBSan; the `fuzz` preset
# (CMakePresets.json) sets it with clang-14 in build-fuzz/, the main build stays GCC.
option(FOOTHOLD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FootholdDefaults)

include(FootholdCoreDependencies)
find_package(CLI11 2.1 CONFIG REQUIRED)  # the command lines (header-only)
# Service: wire API, store, daemon.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of map artifacts
find_package(prometheus-cpp CONFIG REQUIRED)  # footholdd --metrics-listen
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
# Replay in a physics engine (sim/ only).
find_package(mujoco 2.2 REQUIRED)
# Debian 12's mujoco package config lists /usr/include/libqhull_r/, which only libqhull-dev (not
# a dependency, and not needed by the public headers) creates; CMake refuses a target with a
# missing include directory, so keep the ones that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing)
foreach(dir IN LISTS _mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND _mujoco_existing "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing}")

if(FOOTHOLD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(FOOTHOLD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(text)
add_subdirectory(core)
add_subdirectory(storage)
add_subdirectory(proto)
add_subdirectory(sim)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(builder)
add_subdirectory(tools)
if(FOOTHOLD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FOOTHOLD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
