foothold_test(robot_test SOURCES model_test.cc urdf_import_test.cc LIBS foothold::robot)
target_compile_definitions(robot_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
