# tests/scale: many daemons. Map artifacts and read-only databases through the real CLI,
# replicas behind one client-side balanced target, metrics scraped over HTTP, the manifests
# of deploy/ checked statically.
if(NOT TARGET footholdd)
  return()
endif()
foothold_test(artifact_cli_test SOURCES artifact_cli_test.cc LIBS foothold_test_cli foothold_storage)
add_library(foothold_test_scrape STATIC scrape.cc)
target_include_directories(foothold_test_scrape PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
foothold_strict(foothold_test_scrape)
foothold_test(replicas_test SOURCES replicas_test.cc
              LIBS foothold_client foothold_test_process foothold_test_scrape)
foothold_test(metrics_test SOURCES metrics_test.cc
              LIBS foothold_client foothold_test_process foothold_test_scrape)
if(TARGET foothold-build)
  foothold_test(builder_test SOURCES builder_test.cc LIBS foothold_test_cli foothold_storage)
  target_compile_definitions(builder_test PRIVATE FOOTHOLD_BUILD_PATH="$<TARGET_FILE:foothold-build>")
  add_dependencies(builder_test foothold-build)
endif()
# The numbers of docs/scale-out.md; not run by ctest.
add_executable(scale_numbers scale_numbers.cc)
target_link_libraries(scale_numbers PRIVATE foothold_client foothold_test_process foothold_test_scrape)
foothold_strict(scale_numbers)
