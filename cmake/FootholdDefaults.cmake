# Shared compile settings for Foothold's own targets (never applied to generated code).
# The source root; core/ also configures on its own (cmake -S core), where this is its parent.
get_filename_component(FOOTHOLD_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
# __FILE__ (assertions, log locations) names sources relative to the root: no absolute source
# path is compiled into a binary.
add_compile_options("-fmacro-prefix-map=${FOOTHOLD_ROOT}/=")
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

# foothold_test(<name> SOURCES ... LIBS ... [NO_DISCOVER]): a GoogleTest binary registered
# with ctest, a ctest test per case (NO_DISCOVER: the caller registers its cases itself, e.g.
# with fixtures).
function(foothold_test name)
  cmake_parse_arguments(ARG "NO_DISCOVER" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  foothold_strict(${name})
  include(GoogleTest)
  if(NOT ARG_NO_DISCOVER)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
  endif()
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

# foothold_include_own_folder(<target>): the target's include directory holds its own folder
# only: "core/geometry/surface.h" resolves through build/include/<target>/core/geometry, a link
# to the folder. A target therefore sees its own headers and those of the libraries it links,
# nothing else: core cannot include server/, storage/ or client/, even by accident.
function(foothold_include_own_folder target)
  file(RELATIVE_PATH folder "${FOOTHOLD_ROOT}" "${CMAKE_CURRENT_SOURCE_DIR}")
  set(include_dir "${CMAKE_BINARY_DIR}/include/${target}")
  get_filename_component(link_parent "${include_dir}/${folder}" DIRECTORY)
  file(MAKE_DIRECTORY "${link_parent}")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${include_dir}/${folder}" SYMBOLIC)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE "$<BUILD_INTERFACE:${include_dir}>")
  else()
    target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${include_dir}>")
  endif()
endfunction()

# foothold_library(<target> [INTERFACE] [SOURCES ...] [PUBLIC ...] [PRIVATE ...]): a library of
# ours with our warnings, its own folder as include directory, and the alias
# foothold::<target without foothold_>.
function(foothold_library target)
  cmake_parse_arguments(ARG "INTERFACE" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC})
  else()
    add_library(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    foothold_strict(${target})
  endif()
  foothold_include_own_folder(${target})
  string(REGEX REPLACE "^foothold_" "" alias "${target}")
  add_library(foothold::${alias} ALIAS ${target})
endfunction()
