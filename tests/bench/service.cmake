# Service load benchmark (plan RPC throughput and latency over loopback against a real
# footholdd). A plain executable, not Google Benchmark: percentiles need one merged sample.
if(TARGET footholdd AND TARGET foothold_test_process)
  add_executable(bench_service ${CMAKE_CURRENT_SOURCE_DIR}/bench_service.cc)
  target_link_libraries(bench_service PRIVATE foothold_client foothold_test_process Threads::Threads)
  foothold_strict(bench_service)
  # CI smoke run: a few milliseconds per client count.
  add_test(NAME bench_service.smoke COMMAND bench_service --seconds 0.05 --clients 1,8)
  set_tests_properties(bench_service.smoke PROPERTIES LABELS "bench-smoke" TIMEOUT 120)
endif()
