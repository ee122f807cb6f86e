foothold_test(ik_test SOURCES ik_test.cc penetration_test.cc singular_test.cc
              LIBS foothold::ik foothold::geometry)
target_compile_definitions(ik_test PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
