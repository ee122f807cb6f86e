# K-step reachability map: build at several ds in the thesis room, and queries.
foothold_bench(bench_kstep SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_kstep.cc
               LIBS foothold::kstep foothold::geometry)
