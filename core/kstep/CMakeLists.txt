# core/kstep: the K-step reachability map (thesis chapter 5).
foothold_library(foothold_kstep
  SOURCES array.cc arrivals.cc assignment.cc discretize.cc free_pairs.cc goal_directions.cc goal_disc.cc
          huge_page_reserve.cc huge_pages.cc map.cc plan_query.cc serialization.cc successor_index.cc trajectory_set.cc
          worker_team.cc
  PUBLIC foothold::common foothold::geometry absl::status absl::statusor absl::str_format Eigen3::Eigen
         Threads::Threads)
