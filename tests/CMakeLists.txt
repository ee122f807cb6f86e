# Tests by module; every directory owns its CMakeLists.txt.
set(FOOTHOLD_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
set(FOOTHOLD_DEPLOY_DIR ${PROJECT_SOURCE_DIR}/deploy)
foreach(module geometry kstep robot kinematics statics ik pim storage render server cli sim scale deploy)
  add_subdirectory(${module})
endforeach()
if(FOOTHOLD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
