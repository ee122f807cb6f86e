# tests/cli: the real `foothold` binary end to end against a real footholdd.
if(NOT TARGET footholdd)
  return()
endif()
foothold_test(cli_test SOURCES cli_test.cc LIBS foothold_test_cli)

# The installed CMake package works from another project.
add_test(NAME client_package_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(client_package_test PROPERTIES LABELS "package" TIMEOUT 300)

# Recovery maps end to end (robots, recovery build, masked plans, batch, restart). The map its
# cases plan on is built once per run by RecoveryCliSeed (a ctest fixture), not once per case.
foothold_test(recovery_cli_test SOURCES recovery_cli_test.cc LIBS foothold_test_cli NO_DISCOVER)
gtest_discover_tests(recovery_cli_test TEST_FILTER "RecoveryCliSeed.*" DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS recovery_cli_test FIXTURES_SETUP recovery_cli_seed
             ENVIRONMENT "${FOOTHOLD_RECOVERY_SEED_ENV}")
gtest_discover_tests(recovery_cli_test TEST_FILTER "RecoveryCliTest.*" DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS recovery_cli_test FIXTURES_REQUIRED recovery_cli_seed
             ENVIRONMENT "${FOOTHOLD_RECOVERY_SEED_ENV}")

# kstep-gravity maps end to end (build, plan with pictures, export, batch, restart, bad input).
foothold_test(gravity_cli_test SOURCES gravity_cli_test.cc LIBS foothold_test_cli)
# Issue 15: the inputs that crashed or wedged footholdd, end to end.
foothold_test(hardening_cli_test SOURCES hardening_cli_test.cc LIBS foothold_test_cli foothold_storage)
# Issue 13: a start a holed map does not reach, answered after growth; a kill while growing.
foothold_test(growth_cli_test SOURCES growth_cli_test.cc
              LIBS foothold_test_cli foothold_server foothold_storage)
