# Replan after a motor failure over RPC against a real footholdd (recovery map, flat ground):
# one client's latency and plans/s with 8 clients. The smoke run does one round of each.
if(TARGET footholdd AND TARGET foothold_test_process)
  foothold_bench(bench_recovery_service SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_recovery_service.cc
                 LIBS foothold_client foothold_test_process Threads::Threads)
  set_tests_properties(bench_recovery_service.smoke PROPERTIES TIMEOUT 300)
endif()
