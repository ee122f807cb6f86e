# tests/deploy: the Kubernetes manifests and the Dockerfile, parsed (python3-yaml) and their
# commands run against the real binaries.
if(NOT TARGET foothold-build)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME deploy_manifests_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_manifests.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:footholdd>)
set_tests_properties(deploy_manifests_test PROPERTIES LABELS "deploy" TIMEOUT 600)
