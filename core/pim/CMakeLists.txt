# core/pim: the global pseudo-inverse map and the recovery planner (thesis chapters 3 and 4).
add_library(foothold_pim
  contact_state.cc
  torque_need.cc
  roadmap.cc
  roadmap_check.cc
  sampling.cc
  placement.cc
  pose_check.cc
  reachable.cc
  pseudo_inverse.cc
  balance.cc
  builder.cc
  build_check.cc
  shard_codec.cc
  build_estimate.cc
  densify.cc
  frontier.cc
  masked_map.cc
  query.cc
  standing.cc
  steering.cc
  named_poses.cc
  settle.cc
  abilities.cc
  recovery_query.cc)
add_library(foothold::pim ALIAS foothold_pim)
target_include_directories(foothold_pim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_pim
  PUBLIC foothold::common foothold::geometry foothold::robot foothold::kinematics foothold::statics
         foothold::ik
         Eigen3::Eigen absl::status absl::statusor Threads::Threads
  PRIVATE absl::strings absl::str_format)
foothold_strict(foothold_pim)
