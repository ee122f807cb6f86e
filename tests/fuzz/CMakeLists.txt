# tests/fuzz: libFuzzer targets, built by the `fuzz` preset (clang-14, ASan + UBSan; see
# CMakePresets.json and docs/hardening.md "Fuzzing"). ctest smoke-runs each for
# FOOTHOLD_FUZZ_SECONDS (20) from its seed corpus in tests/fuzz/corpus/<target>, and replays
# every kept regression input (tests/fuzz/regressions/<target>).
set(FOOTHOLD_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzzer runs under ctest")
# An input that runs longer is a failure (a timeout artifact). 5 s, not the 1 s target: the
# sanitizers slow the code ~10x and a shared machine can stall a process for seconds (such
# timeouts re-ran in under 1 s: docs/hardening.md). Inputs over 1 s are reported either way.
set(FOOTHOLD_FUZZ_TIMEOUT 5 CACHE STRING "seconds one fuzz input may take")
set(FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(foothold_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FOOTHOLD_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
                                             FOOTHOLD_FUZZ_CORPUS_DIR="${FUZZ_CORPUS_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  foothold_strict(${name})
  # A scratch corpus in the build tree (seeded from the repository's), so runs never write
  # into the source tree; -rss_limit_mb and -timeout make a leak or a slow input a failure.
  # A crash, leak or slow input lands in artifacts/ as <target>-crash-<sha1> (keep it in
  # regressions/<target>/ with its fix and a unit test).
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   $<TARGET_FILE:${name}> -max_total_time=${FOOTHOLD_FUZZ_SECONDS}
                   -timeout=${FOOTHOLD_FUZZ_TIMEOUT} -report_slow_units=1
                   -rss_limit_mb=2048 -print_final_stats=1
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                   ${work} ${FUZZ_CORPUS_DIR}/${name})
  math(EXPR timeout "${FOOTHOLD_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" FIXTURES_REQUIRED fuzz-corpus
                                               TIMEOUT ${timeout})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    add_test(NAME fuzz.${name}.regressions
             COMMAND $<TARGET_FILE:${name}> -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS "fuzz")
  endif()
endfunction()

add_test(NAME fuzz.corpus-dirs COMMAND ${CMAKE_COMMAND} -E make_directory
         ${CMAKE_CURRENT_BINARY_DIR}/artifacts ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_surface_json ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_robot
         ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_cli_inputs ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_kstep_blob
         ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_recovery_blob ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_requests)
set_tests_properties(fuzz.corpus-dirs PROPERTIES FIXTURES_SETUP fuzz-corpus)

foothold_fuzzer(fuzz_surface_json LIBS foothold::geometry)
foothold_fuzzer(fuzz_robot LIBS foothold::robot)
foothold_fuzzer(fuzz_cli_inputs LIBS foothold_cli_parsers)
foothold_fuzzer(fuzz_kstep_blob LIBS foothold::kstep foothold::geometry)
foothold_fuzzer(fuzz_recovery_blob LIBS foothold::pim foothold::robot foothold::geometry)
foothold_fuzzer(fuzz_requests LIBS foothold_server)
# What the fuzz preset and deploy/test.sh build: the fuzzers, not the whole tree under clang.
add_custom_target(fuzzers DEPENDS fuzz_surface_json fuzz_robot fuzz_cli_inputs fuzz_kstep_blob
                                  fuzz_recovery_blob fuzz_requests)
