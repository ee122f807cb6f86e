# K-step reachability map: build at several ds and thread counts in the thesis room against
# the previous build (the tests' reference), the growth exponent in N, loads and queries.
if(TARGET foothold_kstep_reference)
  foothold_bench(bench_kstep SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_kstep.cc OWN_MAIN
                 LIBS foothold::kstep foothold_kstep_reference foothold::geometry
                 SMOKE_ARGS "--benchmark_filter=BM_Build/(1000|250)/|BM_Reference/(1000|250)/|BM_Deserialize/250/|BM_Query/250")
endif()
