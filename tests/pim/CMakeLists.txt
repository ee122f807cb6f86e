foothold_test(pim_tests
  SOURCES sampling_test.cc torque_need_test.cc minimum_torque_test.cc
  LIBS foothold::pim foothold::statics)
target_compile_definitions(pim_tests PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
