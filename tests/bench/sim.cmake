# MuJoCo replay: compile, 10 s holds on flat and curved ground, the prone plan. The smoke run leaves out the
# prone replay (it builds a map first).
foothold_bench(bench_sim SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim.cc LIBS foothold::sim foothold::pim
               SMOKE_ARGS --benchmark_filter=BM_Compile|BM_Hold)
target_compile_definitions(bench_sim PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
