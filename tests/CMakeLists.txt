# Tests by module; every directory owns its CMakeLists.txt.
set(FOOTHOLD_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
set(FOOTHOLD_DEPLOY_DIR ${PROJECT_SOURCE_DIR}/deploy)
foreach(module text geometry kstep kstep_gravity robot kinematics statics ik pim storage render server cli sim crash scale deploy)
  add_subdirectory(${module})
endforeach()
if(FOOTHOLD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# The binary seeds of the fuzz corpora (tests/fuzz/make_seeds.cc): a tool, not a test.
add_executable(fuzz_make_seeds ${PROJECT_SOURCE_DIR}/tests/fuzz/make_seeds.cc)
target_link_libraries(fuzz_make_seeds PRIVATE foothold::pim foothold::kstep foothold_proto)
target_compile_definitions(fuzz_make_seeds PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
foothold_strict(fuzz_make_seeds)
