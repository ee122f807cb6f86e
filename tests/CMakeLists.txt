# Tests by module; every directory owns its CMakeLists.txt. Tests may include any header of the
# tree (internal ones too) and their helpers under tests/; the libraries see only their own.
include_directories(${PROJECT_SOURCE_DIR})
set(FOOTHOLD_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
set(FOOTHOLD_DEPLOY_DIR ${PROJECT_SOURCE_DIR}/deploy)
# The database with skeleton5's step-0.3 flat map that CLI test cases start from, built once
# per run by RecoveryCliSeed (the ctest fixture recovery_cli_seed, tests/cli).
set(FOOTHOLD_RECOVERY_SEED_ENV "FOOTHOLD_TEST_SEED_DB=${CMAKE_BINARY_DIR}/tests/recovery_cli_seed.db")
foreach(module common text geometry kstep kstep_gravity robot kinematics statics ik pim storage render server cli sim crash scale deploy layering)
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
