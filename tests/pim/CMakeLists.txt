foothold_test(pim_tests
  SOURCES sampling_test.cc torque_need_test.cc minimum_torque_test.cc builder_test.cc roadmap_test.cc
          recovery_test.cc supine_analysis_test.cc
  LIBS foothold::pim foothold::statics)
target_compile_definitions(pim_tests PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
# The pre-build size estimate against real maps (two small builds).
foothold_test(pim_build_estimate_test SOURCES build_estimate_test.cc LIBS foothold::pim)
target_compile_definitions(pim_build_estimate_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")

# Development probe for map connectivity (not run by ctest).
add_executable(pim_probe recovery_probe.cc)
target_link_libraries(pim_probe PRIVATE foothold::pim GTest::gtest)
target_compile_definitions(pim_probe PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(pim_probe)

# The thesis's recovery experiments on one map per ground (not run by ctest; numbers for the README).
add_executable(pim_experiments thesis_experiments.cc)
target_link_libraries(pim_experiments PRIVATE foothold::pim GTest::gtest)
target_compile_definitions(pim_experiments PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(pim_experiments)


# Masked against rebuilt maps over many starts and limits (not run by ctest; README numbers).
add_executable(pim_completeness mask_completeness.cc)
target_link_libraries(pim_completeness PRIVATE foothold::pim GTest::gtest)
target_compile_definitions(pim_completeness PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(pim_completeness)

# Development tool: flood fill from sitting over a grid of foot-on-the-ground poses (not run by ctest).
add_executable(pim_supine_flood supine_flood.cc)
target_link_libraries(pim_supine_flood PRIVATE foothold::pim GTest::gtest)
target_compile_definitions(pim_supine_flood PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(pim_supine_flood)
