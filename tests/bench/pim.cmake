# Recovery map: build per lattice step (samples, vertices, memory), the prone query under
# uniform and weak-elbow limits, masked replan against rebuild, mask decisions. The smoke run
# builds only the coarsest map.
foothold_bench(bench_pim SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_pim.cc LIBS foothold::pim
               SMOKE_ARGS --benchmark_filter=BM_Build/40|BM_MaskClassify|BM_MaskedReplanVsRebuild/40)
target_compile_definitions(bench_pim PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
