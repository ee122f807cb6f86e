# Physics under the recovery planner: one feasibility check, one IK solve, one Slidable call.
foothold_bench(bench_physics SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_physics.cc
               LIBS foothold::statics foothold::ik foothold::geometry)
target_compile_definitions(bench_physics PRIVATE FOOTHOLD_DEPLOY_DIR="${FOOTHOLD_DEPLOY_DIR}")
