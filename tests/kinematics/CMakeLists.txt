foothold_test(kinematics_test SOURCES kinematics_test.cc LIBS foothold::kinematics)
target_compile_definitions(kinematics_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
