foothold_test(pim_tests
  SOURCES sampling_test.cc arc_lattice_test.cc partners_test.cc torque_need_test.cc minimum_torque_test.cc
          builder_test.cc roadmap_test.cc recovery_test.cc supine_analysis_test.cc plan_checker.cc settle_test.cc
          recovery_query_test.cc recovery_map_test.cc
  LIBS foothold::pim foothold::statics)
target_compile_definitions(pim_tests PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
# Maps that grow where a query fails (issue 13).
foothold_test(pim_grow_test SOURCES grow_test.cc LIBS foothold::pim)
target_compile_definitions(pim_grow_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
# The pre-build size estimate against real maps (two small builds).
foothold_test(pim_build_estimate_test SOURCES build_estimate_test.cc LIBS foothold::pim)
target_compile_definitions(pim_build_estimate_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")

# Issue 15: build parameters in range, cancellation within a second, blobs that lie.
foothold_test(pim_hardening_test SOURCES build_check_test.cc cancel_test.cc memory_test.cc
              LIBS foothold::pim foothold::kstep)
target_compile_definitions(pim_hardening_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
