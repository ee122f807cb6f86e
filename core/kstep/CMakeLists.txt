# core/kstep: the K-step reachability map (thesis chapter 5).
add_library(foothold_kstep
  arrivals.cc
  assignment.cc
  discretize.cc
  free_pairs.cc
  goal_directions.cc
  goal_disc.cc
  map.cc
  plan_query.cc
  serialization.cc
  successor_index.cc
  trajectory_set.cc
  worker_team.cc
)
add_library(foothold::kstep ALIAS foothold_kstep)
target_include_directories(foothold_kstep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_kstep PUBLIC foothold::common foothold::geometry absl::status absl::statusor
                                            absl::str_format Eigen3::Eigen Threads::Threads)
foothold_strict(foothold_kstep)
