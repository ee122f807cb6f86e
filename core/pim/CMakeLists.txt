# core/pim: the recovery map and its planner (thesis chapters 3 and 4). Public: recovery_map.h,
# recovery_query.h, contact_state.h; the rest is internal/ (README.md).
foothold_library(foothold_pim
  SOURCES contact_state.cc recovery_map.cc
          internal/abilities.cc internal/answer.cc internal/arc_lattice.cc internal/balance.cc
          internal/build_check.cc internal/build_estimate.cc internal/builder.cc internal/densify.cc internal/frontier.cc
          internal/masked_map.cc internal/model_fingerprint.cc internal/named_poses.cc
          internal/partners.cc internal/placement.cc internal/pose_check.cc internal/pseudo_inverse.cc
          internal/query.cc internal/reachable.cc internal/roadmap.cc internal/roadmap_check.cc
          internal/sampling.cc internal/settle.cc internal/shard_codec.cc internal/standing.cc
          internal/grower.cc internal/steering.cc internal/torque_need.cc
  PUBLIC foothold::geometry foothold::robot foothold::kinematics foothold::statics foothold::ik
         Eigen3::Eigen absl::status absl::statusor Threads::Threads
  PRIVATE foothold::text absl::strings absl::str_format)
