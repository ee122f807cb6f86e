# tests/server: footholdd integration through the client library (real daemon, real DB).
if(NOT TARGET footholdd)
  return()
endif()
add_library(foothold_test_process STATIC testing/process.cc)
target_include_directories(foothold_test_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(foothold_test_process PUBLIC
  FOOTHOLDD_PATH="$<TARGET_FILE:footholdd>"
  FOOTHOLD_CLI_PATH="$<TARGET_FILE:foothold>"
  FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(foothold_test_process)
# The binaries the tests spawn must be built first.
add_dependencies(foothold_test_process footholdd foothold)
# The CLI end-to-end fixture (a daemon on a fresh database + the CLI aimed at it).
add_library(foothold_test_cli STATIC testing/cli_daemon.cc)
target_link_libraries(foothold_test_cli PUBLIC foothold_test_process nlohmann_json::nlohmann_json
                                               GTest::gtest GTest::gmock)
foothold_strict(foothold_test_cli)

foothold_test(server_test SOURCES server_test.cc LIBS foothold_client foothold_test_process)
foothold_test(server_config_test SOURCES config_test.cc LIBS foothold_server foothold_test_process)
foothold_test(server_map_cache_test SOURCES map_cache_test.cc LIBS foothold_server foothold_test_process)
foothold_test(server_guard_test SOURCES guard_test.cc LIBS foothold_server)
foothold_test(recovery_points_test SOURCES recovery_points_test.cc LIBS foothold_server)
target_compile_definitions(recovery_points_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_test(recovery_server_test SOURCES recovery_server_test.cc
              LIBS foothold_client foothold_test_process)
foothold_test(recovery_limits_test SOURCES recovery_limits_test.cc
              LIBS foothold_client foothold_test_process)
# Issue 15: raw requests, streams held open, stored blobs that lie.
foothold_test(hardening_server_test SOURCES hardening_server_test.cc
              LIBS foothold_client foothold_test_process foothold_test_scrape SQLite::SQLite3)
target_include_directories(hardening_server_test PRIVATE ${PROJECT_SOURCE_DIR})
# Issue 12: a plan whose client cancels stops on the server and frees its planning thread.
foothold_test(plan_cancel_test SOURCES plan_cancel_test.cc LIBS foothold_client foothold_test_process)
foothold_test(drain_test SOURCES drain_test.cc LIBS foothold_client foothold_test_process)
# Issue 13: grown recovery maps stored as versions, served, and kept across a restart.
foothold_test(server_map_growth_test SOURCES map_growth_test.cc
              LIBS foothold_server foothold_test_process foothold::pim)
target_include_directories(server_map_growth_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(server_map_growth_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
