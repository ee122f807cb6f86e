foothold_test(pim_tests
  SOURCES sampling_test.cc torque_need_test.cc minimum_torque_test.cc builder_test.cc roadmap_test.cc
          recovery_test.cc supine_analysis_test.cc plan_checker.cc settle_test.cc
          recovery_query_test.cc recovery_map_test.cc
  LIBS foothold::pim foothold::statics)
target_compile_definitions(pim_tests PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
# The pre-build size estimate against real maps (two small builds).
foothold_test(pim_build_estimate_test SOURCES build_estimate_test.cc LIBS foothold::pim)
target_compile_definitions(pim_build_estimate_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")

# pim_tool(<name> <source>): a development tool on the shipped robot and grounds, not run by
# ctest; its output is what the README quotes.
function(pim_tool name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE foothold::pim GTest::gtest)
  target_compile_definitions(${name} PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
  foothold_strict(${name})
endfunction()

pim_tool(pim_probe recovery_probe.cc)            # map connectivity, supine reachability
pim_tool(pim_experiments thesis_experiments.cc)  # the thesis's 4.4 experiments, one map per ground
pim_tool(pim_completeness mask_completeness.cc)  # masked against rebuilt maps
pim_tool(pim_supine_flood supine_flood.cc)       # flood fill from sitting, foot and hand down
pim_tool(pim_pose pose_probe.cc)                 # a named fallen pose, contact by contact

# Issue 15: build parameters in range, cancellation within a second, blobs that lie.
foothold_test(pim_hardening_test SOURCES build_check_test.cc cancel_test.cc memory_test.cc
              LIBS foothold::pim foothold::kstep)
target_compile_definitions(pim_hardening_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
