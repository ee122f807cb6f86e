# core/pim: the recovery map and its planner (thesis chapters 3 and 4). Public: recovery_map.h,
# recovery_query.h, contact_state.h; the rest is internal/ (README.md).
add_library(foothold_pim
  contact_state.cc
  recovery_map.cc
  internal/model_fingerprint.cc
  internal/torque_need.cc
  internal/roadmap.cc
  internal/roadmap_check.cc
  internal/sampling.cc
  internal/placement.cc
  internal/pose_check.cc
  internal/reachable.cc
  internal/pseudo_inverse.cc
  internal/balance.cc
  internal/builder.cc
  internal/build_check.cc
  internal/shard_codec.cc
  internal/build_estimate.cc
  internal/densify.cc
  internal/frontier.cc
  internal/masked_map.cc
  internal/query.cc
  internal/standing.cc
  internal/steering.cc
  internal/named_poses.cc
  internal/settle.cc
  internal/abilities.cc
  internal/answer.cc)
add_library(foothold::pim ALIAS foothold_pim)
target_include_directories(foothold_pim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foothold_pim
  PUBLIC foothold::geometry foothold::robot foothold::kinematics foothold::statics foothold::ik
         Eigen3::Eigen absl::status absl::statusor Threads::Threads
  PRIVATE absl::strings absl::str_format)
foothold_strict(foothold_pim)
