foothold_test(pim_tests
  SOURCES sampling_test.cc torque_need_test.cc minimum_torque_test.cc builder_test.cc roadmap_test.cc
          recovery_test.cc
  LIBS foothold::pim foothold::statics)
target_compile_definitions(pim_tests PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")

# Development probe for map connectivity (not run by ctest).
add_executable(pim_probe recovery_probe.cc)
target_link_libraries(pim_probe PRIVATE foothold::pim GTest::gtest)
target_compile_definitions(pim_probe PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(pim_probe)
