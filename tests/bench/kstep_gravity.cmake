# Gravity K-step map: build time and memory against ds x speed bins, load, query.
foothold_bench(bench_kstep_gravity SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_kstep_gravity.cc
               LIBS foothold::kstep_gravity foothold::geometry
               SMOKE_ARGS "--benchmark_filter=BM_Build/(1000|500)/|BM_Query/500")
