# find_package(foothold) from another project: install the build tree into a temp prefix,
# configure and build tests/cli/consumer against it, and run the result.
#   cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... -P package_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
step(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G Ninja
     -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# No server on port 1: the consumer must run and report it as unreachable (exit code 1).
execute_process(COMMAND ${WORK_DIR}/build/consumer 127.0.0.1:1 RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
if(NOT rc EQUAL 1 OR NOT out MATCHES "127.0.0.1:1")
  message(FATAL_ERROR "consumer: exit ${rc}, output '${out}'")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "find_package(foothold) consumer built and ran")
