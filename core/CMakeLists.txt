# core/: pure computation. No gRPC, no SQLite, no logging sinks, no simulator (docs/design.md).
# It also configures on its own, with only its own dependencies: cmake -S core -B build-core.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(foothold_core VERSION 0.1.0 LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/../cmake")
  include(FootholdDefaults)
  include(FootholdCoreDependencies)
  add_subdirectory(../text text)  # header-only helpers the core shares with the client
endif()

foreach(module common geometry kstep kstep_gravity robot kinematics statics ik pim)
  add_subdirectory(${module})
endforeach()
