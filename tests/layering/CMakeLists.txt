# tests/layering: the build enforces the layers (include directories, core alone, no source
# path in the binaries), checked with the real compiler and the real binaries.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR})
add_test(NAME layering.includes COMMAND ${check} includes)
add_test(NAME layering.core_configures_alone COMMAND ${check} core)
set_tests_properties(layering.includes layering.core_configures_alone
                     PROPERTIES LABELS "layering" TIMEOUT 300)
if(TARGET foothold-build)
  add_test(NAME layering.no_source_path_in_binaries COMMAND ${check} binaries)
  set_tests_properties(layering.no_source_path_in_binaries PROPERTIES LABELS "layering" TIMEOUT 60)
endif()
