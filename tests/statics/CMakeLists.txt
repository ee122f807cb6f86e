foothold_test(statics_test SOURCES equilibrium_test.cc feasible_test.cc lp_crosscheck_test.cc two_link_leg_test.cc margin_test.cc
              LIBS foothold::statics)
target_compile_definitions(statics_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_test(statics_nonfinite_test SOURCES nonfinite_test.cc LIBS foothold::statics foothold::robot)
target_compile_definitions(statics_nonfinite_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
