# Shared compile settings for Foothold's own targets (never applied to generated code).
if(FOOTHOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FOOTHOLD_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FOOTHOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# foothold_strict(<target>): our warning policy; every target we write calls it.
# GCC 12 at -O3 reports std::string concatenation inside libstdc++ as overlapping memcpy
# (-Wrestrict, GCC bug 105329, a false positive): it stays a warning there, not an error.
function(foothold_strict target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
                                           -Wno-missing-field-initializers)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-error=restrict)
  endif()
endfunction()

# foothold_test(<name> SOURCES ... LIBS ...): a GoogleTest binary registered with ctest.
function(foothold_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  foothold_strict(${name})
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
endfunction()

# foothold_bench(<name> SOURCES ... LIBS ... [SMOKE_ARGS ...] [OWN_MAIN]): a Google Benchmark
# binary (OWN_MAIN: the sources define main, e.g. for a reporter of their own). CI
# smoke-runs it with a tiny --benchmark_min_time (plus SMOKE_ARGS, e.g. a filter that leaves
# out the heavy cases) through the ctest label "bench-smoke".
function(foothold_bench name)
  cmake_parse_arguments(ARG "OWN_MAIN" "" "SOURCES;LIBS;SMOKE_ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  if(NOT ARG_OWN_MAIN)
    target_link_libraries(${name} PRIVATE benchmark::benchmark_main)
  endif()
  foothold_strict(${name})
  add_test(NAME ${name}.smoke COMMAND ${name} --benchmark_min_time=0.001 ${ARG_SMOKE_ARGS})
  set_tests_properties(${name}.smoke PROPERTIES LABELS "bench-smoke")
endfunction()
