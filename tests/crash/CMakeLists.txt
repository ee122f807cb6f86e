# tests/crash: footholdd killed with SIGKILL at random moments during builds, publishes and
# plan traffic, N rounds on one database (kill_rounds.py: integrity, no half-written map,
# acknowledged writes kept, golden plans byte for byte). CI runs FOOTHOLD_CRASH_ROUNDS (5);
# docs/hardening.md has the 50-round run. The single mid-build kill is tests/storage.
if(NOT TARGET footholdd OR NOT TARGET foothold)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(FOOTHOLD_CRASH_ROUNDS 5 CACHE STRING "kill rounds of the crash test")
add_test(NAME crash.kill_rounds
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/kill_rounds.py
                 --footholdd $<TARGET_FILE:footholdd> --foothold $<TARGET_FILE:foothold>
                 --deploy-dir ${FOOTHOLD_DEPLOY_DIR} --rounds ${FOOTHOLD_CRASH_ROUNDS})
math(EXPR crash_timeout "120 + 30 * ${FOOTHOLD_CRASH_ROUNDS}")
set_tests_properties(crash.kill_rounds PROPERTIES LABELS "crash" TIMEOUT ${crash_timeout})
